package org.wormsim.bench;

import java.util.Locale;
import org.wormsim.base.CpuClock;
import org.wormsim.control.Controller;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.Simulation;

/**
 * Simulated seconds per wall-clock second, and per CPU second of the simulating thread (that is, on
 * one core), of a worm run on its configured engine and numerics, after an untimed warm-up run for
 * the JIT. Nothing is written.
 */
public final class SimBench {
    /**
     * The figures of one run.
     *
     * @param config what ran
     * @param seconds simulated seconds timed
     * @param wallS wall-clock seconds they took
     * @param cpuS CPU seconds of the simulating thread
     */
    public record Report(WormConfig config, double seconds, double wallS, double cpuS) {
        /** The report as printed by {@code bench sim}. */
        public String text() {
            long steps = Math.round(seconds / config.numerics().stepS());
            return String.format(Locale.ROOT, "engine %s, step %.3g ms, control %.3g ms, %.0f simulated s%n",
                    config.numerics().engine(), config.numerics().stepMs(), config.numerics().controlIntervalMs(), seconds)
                    + String.format(Locale.ROOT, "wall %.3f s, thread CPU %.3f s, %.1f µs per step%n", wallS, cpuS,
                    1e6 * cpuS / steps)
                    + String.format(Locale.ROOT, "speed: %.2f x real time (wall), %.2f x real time (one core, thread CPU)%n",
                    seconds / wallS, seconds / cpuS);
        }
    }

    private SimBench() {
    }

    /** Runs {@code config} for {@code warmupS} untimed, then for {@code seconds} timed. */
    public static Report run(WormConfig config, double seconds, double warmupS) {
        if (warmupS > 0) {
            time(config, warmupS);
        }
        double[] t = time(config, seconds);
        return new Report(config, seconds, t[0], t[1]);
    }

    /** Runs the worm for {@code s} simulated seconds; returns wall and thread-CPU seconds. */
    private static double[] time(WormConfig cfg, double s) {
        long cpu0 = CpuClock.threadNs();
        long wall0 = System.nanoTime();
        try (Simulation sim = new Simulation(Engines.create(cfg), Controller.of(cfg, 0), cfg.numerics())) {
            sim.advanceTo(s);
        }
        return new double[] {(System.nanoTime() - wall0) / 1e9, (CpuClock.threadNs() - cpu0) / 1e9};
    }
}
