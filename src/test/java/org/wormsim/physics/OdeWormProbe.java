package org.wormsim.physics;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.control.CpgController;
import org.wormsim.io.ConfigLoader;
import org.wormsim.model.Engine;
import org.wormsim.model.Environment;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;

/**
 * Measurement harness for {@link OdeWorm} (not a unit test): runs the CPG for a number of simulated
 * seconds per configuration and prints cost and gait measures, then each run's deviation from the
 * first (the reference). Reproduce the tables of docs/PHYSICS.md with
 *
 * <pre>
 * mvn -q -B -o test-compile
 * nice java -cp target/classes:target/test-classes:$(cat cp.txt) org.wormsim.physics.OdeWormProbe \
 *     seconds=20 warmup=5 CORNERS4:2.5:fit:0.1 CORNERS4:10:fit:0.1 ...
 * </pre>
 *
 * where cp.txt comes from {@code mvn -q -o dependency:build-classpath -Dmdep.outputFile=cp.txt}.
 * A run is {@code contacts:stepMs:fit|plain:floor[:quickStepIterations]}; the control interval is the smallest multiple
 * of the step ≥ 10 ms. {@code gap=0.05} relaxes the joint-gap failure threshold (default 0.01 of the
 * shorter segment) so that coarse steps can be measured; the table reports the worst gap seen.
 * {@code perturb=1e-9} scales gravity by 1 + 1e-9: the gait is chaotic (stick–slip friction), so
 * such a run shows how far two practically identical runs drift apart — the noise floor of the
 * comparisons.
 * Cost is reported as wall and thread-CPU time per step (the machine is shared; CPU time is the
 * fairer figure), real-time factor from CPU time.
 */
public final class OdeWormProbe {
    /** Result of one measured run. */
    record Result(String label, double msPerStep, double cpuMsPerStep, double realTime, double gap, double contacts, double speed, double netSpeed,
            double amplitude, double frequency, double[] bends) {
    }

    private OdeWormProbe() {
    }

    /** The default config with the given step and the matching control interval. */
    static WormConfig config(double stepMs) {
        WormConfig base = ConfigLoader.model().defaults();
        double control = stepMs * Math.ceil(10.0 / stepMs - 1e-9);
        return base.withNumerics(new Numerics(Engine.ODE_3D, stepMs, control));
    }

    /** Runs the CPG on {@code config} for {@code seconds}, measuring after {@code warmup}. */
    static Result run(String label, WormConfig config, OdeOptions options, double seconds, double warmup) {
        double frameS = 0.05;
        CpgController cpg = new CpgController(config.cpg());
        GaitMetrics metrics = new GaitMetrics(config.body().lengthUm(), config.body().jointCount());
        int perControl = config.numerics().stepsPerControl();
        double h = config.numerics().stepS();
        long total = Math.round(seconds / h);
        long perFrame = Math.max(1, Math.round(frameS / h));
        long contactSum = 0;
        try (OdeWorm worm = new OdeWorm(config, options)) {
            MuscleActivations a = MuscleActivations.relaxed(config.body().jointCount());
            java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
            long c0 = mx.getCurrentThreadCpuTime();
            long t0 = System.nanoTime();
            for (long s = 0; s < total; s++) {
                if (s % perControl == 0) {
                    a = cpg.update(worm.timeS(), worm.snapshot());
                }
                worm.step(a);
                contactSum += worm.lastContactCount();
                if ((s + 1) % perFrame == 0 && worm.timeS() >= warmup - 1e-9) {
                    metrics.add(worm.snapshot());
                }
            }
            double wall = (System.nanoTime() - t0) * 1e-9;
            double cpu = (mx.getCurrentThreadCpuTime() - c0) * 1e-9;
            double[] bends = new double[metrics.joints()];
            for (int k = 0; k < bends.length; k++) {
                bends[k] = metrics.meanBend(k);
            }
            return new Result(label, 1000 * wall / total, 1000 * cpu / total, seconds / cpu, 100 * worm.worstGapFraction(),
                    (double) contactSum / total,
                    metrics.forwardSpeed(), metrics.netSpeed(), metrics.amplitude(), metrics.frequency(), bends);
        }
    }

    /**
     * @param gapLimit joint-gap failure threshold (fraction of the shorter segment)
     * @param perturb relative change of gravity: a run that differs only by round-off, to see the spread
     */
    static Result run(String spec, double seconds, double warmup, double gapLimit, double perturb) {
        String[] p = spec.split(":");
        ContactModel c = ContactModel.valueOf(p[0]);
        double step = Double.parseDouble(p[1]);
        boolean fit = p.length < 3 || p[2].equals("fit");
        double floor = p.length < 4 ? 0.1 : Double.parseDouble(p[3]);
        int quick = p.length < 5 ? 0 : Integer.parseInt(p[4]);
        OdeOptions o = OdeOptions.defaults().withContacts(c).withFittedDamping(fit).withStiffnessFloor(floor)
                .withGapFraction(gapLimit).withQuickStep(quick);
        WormConfig cfg = config(step);
        if (perturb != 0) {
            Environment e = cfg.environment();
            cfg = new WormConfig(cfg.body(), cfg.muscles(), new Environment(e.gravityMPerS2() * (1 + perturb), e.friction()),
                    cfg.cpg(), cfg.numerics());
        }
        return run(spec + (perturb != 0 ? " (g×(1+" + perturb + "))" : ""), cfg, o, seconds, warmup);
    }

    /** Largest |Δ mean bend| over joints relative to the reference's bend at that joint, %. */
    static double maxBendDeviation(Result r, Result ref) {
        double worst = 0;
        for (int k = 0; k < ref.bends.length; k++) {
            worst = Math.max(worst, Math.abs(r.bends[k] - ref.bends[k]) / ref.bends[k]);
        }
        return 100 * worst;
    }

    public static void main(String[] args) {
        double seconds = 20;
        double warmup = 5;
        double gapLimit = 0.01;
        double perturb = 0;
        boolean showBends = false;
        List<String> specs = new ArrayList<>();
        for (String a : args) {
            if (a.startsWith("seconds=")) {
                seconds = Double.parseDouble(a.substring(8));
            } else if (a.startsWith("warmup=")) {
                warmup = Double.parseDouble(a.substring(7));
            } else if (a.startsWith("gap=")) {
                gapLimit = Double.parseDouble(a.substring(4));
            } else if (a.startsWith("perturb=")) {
                perturb = Double.parseDouble(a.substring(8));
            } else if (a.equals("bends")) {
                showBends = true;
            } else {
                specs.add(a);
            }
        }
        System.out.printf(Locale.ROOT, "# %g s simulated, measured after %g s%n", seconds, warmup);
        System.out.println("| run | wall ms/step | CPU ms/step | × real time (CPU) | max gap % | contacts | fwd speed µm/s | net µm/s | amplitude % | freq Hz"
                + " | max bend dev % | Δspeed % | Δamp % |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        Result ref = null;
        for (String spec : specs) {
            Result r;
            try {
                r = run(spec, seconds, warmup, gapLimit, perturb);
            } catch (SimulationFailure e) {
                System.out.println("| " + spec + " | FAILED: " + e.getMessage() + " |");
                continue;
            }
            if (ref == null) {
                ref = r;
            }
            System.out.printf(Locale.ROOT, "| %s | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f | %.1f | %.2f | %.3f | %.1f | %+.1f | %+.1f |%n",
                    r.label, r.msPerStep, r.cpuMsPerStep, r.realTime, r.gap, r.contacts, r.speed, r.netSpeed, r.amplitude, r.frequency,
                    maxBendDeviation(r, ref), 100 * (r.speed / ref.speed - 1), 100 * (r.amplitude / ref.amplitude - 1));
            if (showBends) {
                StringBuilder b = new StringBuilder("  bends:");
                for (double x : r.bends) {
                    b.append(String.format(Locale.ROOT, " %.3f", x));
                }
                System.out.println(b);
            }
            System.out.flush();
        }
    }
}
