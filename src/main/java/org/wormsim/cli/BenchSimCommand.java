package org.wormsim.cli;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.wormsim.base.InputException;
import org.wormsim.bench.SimBench;
import org.wormsim.sim.HeadlessRun;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim bench sim}: simulated seconds per wall-clock and per CPU second ({@link SimBench}). */
@Command(name = "sim", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Benchmark the simulator: simulated seconds per wall-clock second.")
public final class BenchSimCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "60", description = "Simulated seconds to time (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", defaultValue = "5", description = "Simulated seconds run first, untimed (default ${DEFAULT-VALUE}).")
    private double warmup;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Override
    public Integer call() {
        if (!(seconds > 0) || seconds > HeadlessRun.MAX_SECONDS || !(warmup >= 0)) {
            throw new InputException("--seconds must be in (0, " + (long) HeadlessRun.MAX_SECONDS
                    + "] and --warmup >= 0");
        }
        SimBench.Report r = SimBench.run(model.load(), seconds, warmup);
        PrintWriter out = spec.commandLine().getOut();
        out.print(r.text());
        out.flush();
        return 0;
    }
}
