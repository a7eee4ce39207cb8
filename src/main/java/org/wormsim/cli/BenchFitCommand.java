package org.wormsim.cli;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.wormsim.base.Bounds;
import org.wormsim.base.InputException;
import org.wormsim.bench.FitBench;
import org.wormsim.sim.MeasuredRun;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim bench fit}: the cost of fit evaluations, one at a time and on every core ({@link FitBench}). */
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
        int n = Bounds.threads(threads);
        FitBench.Report r = FitBench.run(model.load(), new MeasuredRun.Plan(seconds, 4, fps, 0), runs, n);
        PrintWriter out = spec.commandLine().getOut();
        out.print(r.text());
        out.flush();
        return 0;
    }
}
