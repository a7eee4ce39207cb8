package org.wormsim.physics.planar;

import java.util.Locale;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.Friction;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineGait;
import org.wormsim.physics.GaitDeviation;

/**
 * Measurement probe (not a unit test) for the planar engine under the CPG: forward speed,
 * amplitude, wave frequency and wavelength, per-joint mean |bend| (the feature extractor, through
 * {@link EngineGait}), cost, solver statistics and the heading change. Usage (from the repository root):
 *
 * <pre>
 *   mvn -q -B -o test-compile
 *   java -cp target/classes:target/test-classes:$(cat cp.txt) org.wormsim.physics.planar.PlanarProbe \
 *       [stepMs=10] [seconds=40] [warmupS=6.6] [epsUmPerS=1e-3] [fitted=true] [lateral=10] [axial=0.1] [controlMs=10] \
 *       [vs=BASE_STEP_MS] [preset=paper]
 * </pre>
 *
 * The worm is the paper preset's, or {@code preset=NAME}'s (Coulomb friction, whose coefficients the
 * arguments set; by default the preset's own).
 * {@code vs=BASE_STEP_MS} also runs the same worm at that step and prints this run's differences
 * from it ({@link GaitDeviation}), the convergence table of docs/VALIDATION.md §6.
 */
public final class PlanarProbe {
    private PlanarProbe() {
    }

    public static void main(String[] all) {
        String[] args = java.util.Arrays.stream(all).filter(a -> !a.contains("=")).toArray(String[]::new);
        String preset = java.util.Arrays.stream(all).filter(a -> a.startsWith("preset=")).map(a -> a.substring(7))
                .findFirst().orElse("paper");
        double stepMs = arg(args, 0, 10);
        double seconds = arg(args, 1, 40);
        double warmup = arg(args, 2, 6.6);
        double eps = arg(args, 3, 1e-3);
        boolean fitted = args.length <= 4 || Boolean.parseBoolean(args[4]);
        WormConfig base = ModelConfigs.loader().load(preset, null, java.util.List.of());
        double lateral = arg(args, 5, base.environment().friction().lateral());
        double axial = arg(args, 6, base.environment().friction().axial());
        double control = arg(args, 7, base.numerics().controlIntervalMs());
        WormConfig cfg = base.withNumerics(new Numerics(Engine.PLANAR, stepMs, control))
                .withFriction(new Friction(axial, lateral));
        PlanarOptions opt = PlanarOptions.DEFAULT.withFrictionSmoothing(eps).withFittedDamping(fitted);
        PlanarWorm[] last = new PlanarWorm[1];
        EngineGait g = EngineGait.of(cfg, c -> last[0] = new PlanarWorm(c, opt), seconds, warmup);
        System.out.printf(Locale.ROOT, "planar h=%.3g ms eps=%.3g um/s fitted=%s mu_ax=%.3g mu_lat=%.3g control=%.3g ms%n",
                stepMs, eps, fitted, axial, lateral, control);
        System.out.println("  " + g.summary());
        System.out.printf(Locale.ROOT, "  newton iterations/step %.2f, line searches/step %.2f, unconverged steps %d, heading change %.1f deg%n",
                last[0].meanNewtonIterations(), last[0].meanLineSearches(), last[0].unconvergedSteps(), Math.toDegrees(g.headingChangeRad()));
        for (String a : all) {
            if (a.startsWith("vs=")) {
                double baseMs = Double.parseDouble(a.substring(3));
                EngineGait ref = EngineGait.of(cfg.withNumerics(new Numerics(Engine.PLANAR, baseMs, control)),
                        c -> new PlanarWorm(c, opt), seconds, warmup);
                System.out.printf(Locale.ROOT, "  this run against h=%.3g ms: %s%n", baseMs, new GaitDeviation(ref, g).line());
            }
        }
    }

    private static double arg(String[] a, int i, double def) {
        return a.length > i ? Double.parseDouble(a[i]) : def;
    }
}
