package org.wormsim.cli;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code wormsim bench fit}: the cost of one fit evaluation (a run as {@code fit} makes it,
 * recorded and measured by the feature code), one at a time and with every core busy, so that the
 * evaluations per minute a fit can reach on this machine are known. Figures go into docs/FIT.md.
 */
@Command(name = "fit", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Benchmark fit evaluations: one run at a time, and with all cores busy.")
public final class BenchFitCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--runs", defaultValue = "24", description = "Evaluations timed in each mode (default ${DEFAULT-VALUE}).")
    private int runs;

    @Option(names = "--seconds", defaultValue = "15", description = "Simulated seconds per evaluation (default ${DEFAULT-VALUE}, as fit).")
    private double seconds;

    @Option(names = "--fps", defaultValue = "32", description = "Frames per second recorded (default ${DEFAULT-VALUE}, the S1 clip's).")
    private double fps;

    @Option(names = "--threads", paramLabel = "N", description = "Threads of the parallel mode (default: all cores).")
    private Integer threads;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Override
    public Integer call() throws Exception {
        if (runs < 1 || !(seconds > 4) || seconds > 3600 || !(fps > 0)) {
            throw new InputException("--runs >= 1, --seconds in (4, 3600] and --fps > 0 needed");
        }
        WormConfig cfg = model.load();
        MeasuredRun.Plan plan = new MeasuredRun.Plan(seconds, 4, fps, 0);
        int n = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        time(cfg, plan, Math.max(4, runs / 4), 1);
        double[] one = time(cfg, plan, runs, 1);
        double[] many = time(cfg, plan, runs, n);
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "evaluation: %.0f s run at %.0f frames/s, measured; %d runs a mode%n", seconds, fps, runs);
        out.printf(Locale.ROOT, "one at a time: %.3f s median per evaluation, %.0f evaluations per minute%n", one[0],
                60 * runs / one[1]);
        out.printf(Locale.ROOT, "%d threads: %.3f s median per evaluation, %.0f evaluations per minute (%.2fx one at a time)%n",
                n, many[0], 60 * runs / many[1], one[1] / many[1]);
        out.flush();
        return 0;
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
