package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import org.wormsim.base.Bounds;
import org.wormsim.base.InputException;
import org.wormsim.experiment.Experiment;
import org.wormsim.experiment.ExperimentOutput;
import org.wormsim.sim.MeasuredRun;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code wormsim experiment NAME --out DIR}: runs one of the experiments of docs/VALIDATION.md. */
@Command(name = "experiment", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run an experiment: tail-whip, cpg-timing, friction-ratio (the paper's claims, on the paper's "
                + "model unless --preset says otherwise), gait-adaptation (both controllers from water to "
                + "1e5 mPa·s and on agar, on the default model) or escape (reversal, turn and replay against S1, on n2-agar).")
public final class ExperimentCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "NAME", description = "tail-whip, cpg-timing, friction-ratio, gait-adaptation or escape")
    private String name;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    private Path out;

    @Option(names = "--force", description = "Replace the folder an earlier run wrote at --out, once this one is complete.")
    private boolean force;

    @Option(names = "--seconds", defaultValue = "30", paramLabel = "S", description = "Simulated seconds per run (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", defaultValue = "6.6", paramLabel = "S",
            description = "Seconds not measured at the start, two periods of the paper's CPG (default ${DEFAULT-VALUE}).")
    private double warmup;

    @Option(names = "--threads", paramLabel = "N", description = "Runs in parallel (default: all cores).")
    private Integer threads;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Experiment e = Experiment.named(name);
        if (!(seconds > warmup) || !(warmup >= 0) || seconds > 3600) {
            throw new InputException("--seconds/--warmup: need 0 <= warmup < seconds <= 3600");
        }
        MeasuredRun.Plan plan = new MeasuredRun.Plan(seconds, warmup, 25, 0);
        var cfg = model.withDefaultPreset(e.defaultPreset()).load();
        PrintWriter err = spec.commandLine().getErr();
        Map<String, Double> f;
        try (ProgressBar bar = ProgressBar.onTerminal(err, e.name())) {
            f = ExperimentOutput.runInto(e, cfg, plan, Bounds.threads(threads),
                    out, force, bar);
        }
        PrintWriter o = spec.commandLine().getOut();
        o.println("wormsim experiment " + e.name() + " -> " + out);
        o.println("  claim: " + e.claim());
        o.print(ExperimentOutput.text(f));
        o.flush();
        return 0;
    }
}
