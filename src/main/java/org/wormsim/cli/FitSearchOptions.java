package org.wormsim.cli;

import org.wormsim.fit.Evaluator;
import org.wormsim.fit.FitRun;
import picocli.CommandLine.Option;

/** How long {@code fit} searches and how each evaluation runs: budget, seed, threads, run length, step. */
final class FitSearchOptions {
    @Option(names = "--evaluations", defaultValue = "2000", paramLabel = "N",
            description = "Objective evaluations allowed (default ${DEFAULT-VALUE}).")
    private int evaluations;

    @Option(names = "--minutes", defaultValue = "0", paramLabel = "M",
            description = "Stop after M minutes of wall time (0: no limit; a limit makes the result depend on speed).")
    private double minutes;

    @Option(names = "--seed", defaultValue = "1", paramLabel = "N", description = "Seed of the optimiser (default ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--threads", paramLabel = "N", description = "Simulations in parallel (default: all cores). Results do not depend on it.")
    private Integer threads;

    @Option(names = "--seconds", defaultValue = "15", paramLabel = "S", description = "Simulated seconds per evaluation (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", defaultValue = "4", paramLabel = "S", description = "Seconds not measured at the start (default ${DEFAULT-VALUE}).")
    private double warmup;

    @Option(names = "--sigma", defaultValue = "0.25", paramLabel = "S",
            description = "Initial CMA-ES step, as a fraction of each parameter's range (default ${DEFAULT-VALUE}).")
    private double sigma;

    /** The search's settings; an error names the option. */
    FitRun.Settings settings() {
        return new FitRun.Settings(evaluations, minutes, seed,
                threads == null ? Runtime.getRuntime().availableProcessors() : threads, sigma);
    }

    /** Each evaluation's run; an error names the options. */
    Evaluator.RunLength length() {
        return new Evaluator.RunLength(seconds, warmup);
    }

    /** Whether {@code --threads} was given. */
    boolean threadsGiven() {
        return threads != null;
    }
}
