package org.wormsim.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;

/**
 * The cost of one fit evaluation (a run as {@code fit} makes it, recorded and measured by the
 * feature code), one at a time and with every core busy, so that the evaluations per minute a fit
 * can reach on this machine are known. An untimed quarter of the runs warms the JIT first.
 */
public final class FitBench {
    /**
     * The figures.
     *
     * @param plan the evaluation's run
     * @param runs evaluations timed in each mode
     * @param threads threads of the parallel mode
     * @param oneMedianS median seconds per evaluation, one at a time
     * @param oneWallS wall seconds of all of them, one at a time
     * @param manyMedianS median seconds per evaluation on {@code threads} threads
     * @param manyWallS wall seconds of all of them on {@code threads} threads
     */
    public record Report(MeasuredRun.Plan plan, int runs, int threads, double oneMedianS, double oneWallS,
            double manyMedianS, double manyWallS) {
        /** The report as printed by {@code bench fit}. */
        public String text() {
            return String.format(Locale.ROOT, "evaluation: %.0f s run at %.0f frames/s, measured; %d runs a mode%n",
                    plan.seconds(), plan.fps(), runs)
                    + String.format(Locale.ROOT, "one at a time: %.3f s median per evaluation, %.0f evaluations per minute%n",
                    oneMedianS, 60 * runs / oneWallS)
                    + String.format(Locale.ROOT, "%d threads: %.3f s median per evaluation, %.0f evaluations per minute"
                    + " (%.2fx one at a time)%n", threads, manyMedianS, 60 * runs / manyWallS, oneWallS / manyWallS);
        }
    }

    private FitBench() {
    }

    /** Times {@code runs} evaluations of {@code config} one at a time, then on {@code threads} threads. */
    public static Report run(WormConfig config, MeasuredRun.Plan plan, int runs, int threads)
            throws InterruptedException, ExecutionException {
        time(config, plan, Math.max(4, runs / 4), 1);
        double[] one = time(config, plan, runs, 1);
        double[] many = time(config, plan, runs, threads);
        return new Report(plan, runs, threads, one[0], one[1], many[0], many[1]);
    }

    /** Median seconds per run and total wall seconds of {@code count} runs on {@code threads} threads. */
    private static double[] time(WormConfig cfg, MeasuredRun.Plan plan, int count, int threads)
            throws InterruptedException, ExecutionException {
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        try {
            long start = System.nanoTime();
            List<Future<Double>> fs = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                fs.add(pool.submit(() -> {
                    long t0 = System.nanoTime();
                    MeasuredRun.run(cfg, plan);
                    return (System.nanoTime() - t0) / 1e9;
                }));
            }
            double[] t = new double[count];
            for (int i = 0; i < count; i++) {
                t[i] = fs.get(i).get();
            }
            double wall = (System.nanoTime() - start) / 1e9;
            Arrays.sort(t);
            return new double[] {t[count / 2], wall};
        } finally {
            pool.shutdownNow();
        }
    }
}
