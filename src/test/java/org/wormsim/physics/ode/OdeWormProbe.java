package org.wormsim.physics.ode;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineGait;
import org.wormsim.physics.GaitDeviation;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.physics.WatchedEngine;
import org.wormsim.physics.planar.PlanarWorm;

/**
 * Measurement harness for both engines (not a unit test): runs the CPG for a number of simulated
 * seconds per configuration and prints cost and gait (the feature extractor's, through
 * {@link EngineGait}), then each run's deviation from the first (the reference). Reproduces the
 * tables of docs/VALIDATION.md §6:
 *
 * <pre>
 * mvn -q -B -o test-compile
 * mvn -q -B -o dependency:build-classpath -Dmdep.outputFile=cp.txt
 * java -cp target/classes:target/test-classes:$(cat cp.txt) org.wormsim.physics.ode.OdeWormProbe \
 *     seconds=20 warmup=5 bends ode:2.5 ode:10 ode:10:cfm=1e-4 planar:2.5
 * </pre>
 *
 * A run is {@code engine:stepMs[:key=value…]} with engine {@code ode} or {@code planar}; keys:
 * {@code cfm} and {@code erp} (the support rows' compliance, {@link OdeOptions}), {@code gap} (the
 * joint-gap failure threshold, a fraction of the shorter segment), {@code plain} (backward-Euler
 * joint damping instead of the fitted one), {@code control} (the control interval, ms), and any
 * model key of {@code --set} form written with {@code set.} in front ({@code
 * set.environment.law=COULOMB}). Global arguments: {@code seconds=}, {@code warmup=}, {@code
 * preset=}, {@code bends} (per-joint figures). The control interval is, unless given, the
 * smallest multiple of the step ≥ 10 ms. Cost: thread-CPU time per step and the real-time factor
 * from it; ODE solves per step (more than one when the contact set was corrected) and agar rows.
 */
public final class OdeWormProbe {
    /**
     * One measured run.
     *
     * @param label the run's spec
     * @param gait the run, measured by the feature extractor
     * @param cpuMsPerStep thread CPU time per physics step, ms
     * @param gapPercent worst joint gap seen, % of the shorter adjacent segment (ODE only)
     * @param solvesPerStep ODE solves per step (ODE only)
     * @param rows mean agar rows per solve (ODE only)
     */
    record Result(String label, EngineGait gait, double cpuMsPerStep, double gapPercent, double solvesPerStep,
            double rows) {
    }

    private OdeWormProbe() {
    }

    /** Runs one spec (see the class comment); throws the run's {@link SimulationFailure}. */
    static Result run(String spec, String preset, double seconds, double warmup) {
        String[] p = spec.split(":");
        boolean ode = p[0].equals("ode");
        double step = Double.parseDouble(p[1]);
        OdeOptions o = OdeOptions.defaults();
        List<String> sets = new ArrayList<>();
        double control = step * Math.ceil(10.0 / step - 1e-9);
        for (int i = 2; i < p.length; i++) {
            String[] kv = p[i].split("=", 2);
            switch (kv[0]) {
                case "cfm" -> o = o.withContactSoftness(o.contactErp(), Double.parseDouble(kv[1]));
                case "erp" -> o = o.withContactSoftness(Double.parseDouble(kv[1]), o.contactCfm());
                case "gap" -> o = o.withGapFraction(Double.parseDouble(kv[1]));
                case "plain" -> o = o.withFittedDamping(false);
                case "control" -> control = Double.parseDouble(kv[1]);
                default -> {
                    if (!kv[0].startsWith("set.")) {
                        throw new IllegalArgumentException("unknown run key " + kv[0]);
                    }
                    sets.add(kv[0].substring(4) + "=" + kv[1]);
                }
            }
        }
        WormConfig config = ModelConfigs.loader().load(preset, null, sets)
                .withNumerics(new Numerics(ode ? Engine.ODE_3D : Engine.PLANAR, step, control));
        long total = Math.round(seconds / (step / 1000));
        if (!ode) {
            EngineGait g = EngineGait.of(config, PlanarWorm::new, seconds, warmup);
            g.features();
            return new Result(spec, g, 1000 * g.run().cpuS() / total, 0, 0, 0);
        }
        OdeOptions options = o;
        long[] rows = new long[1];
        OdeWorm[] worm = new OdeWorm[1];
        EngineGait g = EngineGait.of(config, c -> new WatchedEngine<>(worm[0] = new OdeWorm(c, options),
                w -> rows[0] += w.lastAgarRows(), s -> { }), seconds, warmup);
        g.features();
        return new Result(spec, g, 1000 * g.run().cpuS() / total, 100 * worm[0].worstGapFraction(),
                (double) worm[0].solves() / total, (double) rows[0] / total);
    }

    public static void main(String[] args) {
        double seconds = 20;
        double warmup = 5;
        String preset = null;
        boolean showBends = false;
        List<String> specs = new ArrayList<>();
        for (String a : args) {
            if (a.startsWith("seconds=")) {
                seconds = Double.parseDouble(a.substring(8));
            } else if (a.startsWith("warmup=")) {
                warmup = Double.parseDouble(a.substring(7));
            } else if (a.startsWith("preset=")) {
                preset = a.substring(7);
            } else if (a.equals("bends")) {
                showBends = true;
            } else {
                specs.add(a);
            }
        }
        System.out.printf(Locale.ROOT, "# %g s simulated, measured after %g s%s%n", seconds, warmup,
                preset == null ? "" : ", preset " + preset);
        System.out.println("| run | CPU ms/step | × real time (CPU) | solves/step | agar rows | max gap % | fwd speed µm/s"
                + " | amplitude % | freq Hz | Δspeed % | Δamp % | max Δbend % (joint) |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|---|");
        Result ref = null;
        for (String spec : specs) {
            Result r;
            try {
                r = run(spec, preset, seconds, warmup);
            } catch (SimulationFailure e) {
                System.out.println("| " + spec + " | FAILED: " + e.getMessage() + " |");
                continue;
            }
            if (ref == null) {
                ref = r;
            }
            ClipFeatures f = r.gait().features();
            GaitDeviation d = new GaitDeviation(ref.gait(), r.gait());
            System.out.printf(Locale.ROOT, "| %s | %.3f | %.2f | %.2f | %.0f | %.1f | %.2f | %.2f | %.3f | %+.2f | %+.2f | %.1f (J%d) |%n",
                    r.label(), r.cpuMsPerStep(), r.gait().cpuRealTimeFactor(), r.solvesPerStep(), r.rows(),
                    r.gapPercent(), f.meanForwardSpeedUmPerS(), f.amplitudePercent(), f.frequencyHz(),
                    100 * d.speed(), 100 * d.amplitude(), 100 * Math.abs(d.bend(d.worstJoint())), d.worstJoint());
            if (showBends) {
                StringBuilder b = new StringBuilder("  bends:");
                for (double x : r.gait().meanAbsBendRad()) {
                    b.append(String.format(Locale.ROOT, " %.3f", x));
                }
                System.out.println(b);
                System.out.println("  against the first run: " + d.line());
            }
            System.out.flush();
        }
    }
}
