package org.wormsim.cli;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.wormsim.base.Bounds;
import org.wormsim.base.OutputLock;
import org.wormsim.batch.BatchFolder;
import org.wormsim.batch.BatchPlan;
import org.wormsim.batch.Slurm;
import org.wormsim.batch.Sweep;
import org.wormsim.batch.SweepSpec;
import org.wormsim.io.ModelConfigs;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim sweep SPEC.json --out DIR}: simulations over a grid, random or Latin hypercube
 * design of model values, here on all cores or as a SLURM array; {@code sweep.csv} and plots
 * (docs/guides/cluster.md). The folder is locked ({@link OutputLock}) while the sweep writes it.
 */
@Command(name = "sweep", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run simulations over parameter values (grid, random, lhs); sweep.csv and plots of each feature.")
public final class SweepCommand implements Callable<Integer> {
    /** How often a waiting command asks squeue, ms. */
    static final long POLL_MS = 1000;

    @Parameters(paramLabel = "SPEC", description = "Sweep JSON: seconds, design (grid|random|lhs), parameters, samples, seed.")
    private Path specFile;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder: runs/, sweep.csv, plots/.")
    private Path out;

    @Option(names = "--threads", paramLabel = "N", description = "Runs in parallel here (default: all cores). Outputs do not depend on it.")
    private Integer threads;

    @CommandLine.Mixin
    private ResumeOptions folder = new ResumeOptions();

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @CommandLine.Mixin
    private SlurmCliOptions slurm = new SlurmCliOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        int n = Bounds.threads(threads);
        SweepSpec sweep = SweepSpec.read(specFile);
        ObjectNode base = model.tree();
        ModelConfigs.loader().bind(base);
        Sweep.Planned planned = Sweep.plan(specFile, sweep, base, model.describe(), out);
        BatchPlan plan = planned.plan();
        org.wormsim.batch.SlurmOptions slurmOptions = slurm.slurm ? slurm.options() : null;
        if (slurm.slurm) {
            Slurm.requireInstalled();
        }
        PrintWriter o = spec.commandLine().getOut();
        try (OutputLock lock = OutputLock.acquire("--out", out);
                ProgressBar bar = ProgressBar.onTerminal(spec.commandLine().getErr(), "sweep")) {
            BatchFolder.prepare(out, plan, folder.start());
            planned.writeInputs(out, folder.force());
            if (slurm.slurm) {
                return SlurmSubmission.run(out, plan, folder.force(), slurm, slurmOptions, o);
            }
            return BatchFolder.merge(out, BatchFolder.runHere(out, plan, BatchFolder.pending(out, plan, folder.force()),
                    WormsimCommand::runInProcess, n, "runs", o, spec.commandLine().getErr(), f -> {
                        synchronized (bar) {
                            bar.progress(f);
                        }
                    }), o);
        }
    }
}
