package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.wormsim.base.InputException;
import org.wormsim.base.OutputLock;
import org.wormsim.batch.BatchFolder;
import org.wormsim.batch.BatchPlan;
import org.wormsim.batch.JobsReport;
import org.wormsim.batch.SlurmOptions;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim jobs DIR}: the state of every item of a batch folder; resubmit, wait for and merge a
 * SLURM batch, with the folder locked ({@link OutputLock}) while doing so.
 */
@Command(name = "jobs", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Show done/running/failed per item of a batch folder (sweep, analyze or fit with --slurm).")
public final class JobsCommand implements Callable<Integer> {
    @Parameters(paramLabel = "DIR", description = "The batch folder (the --out of sweep, analyze or fit).")
    private Path dir;

    @Option(names = "--collect", description = "Write the merged outputs (sweep.csv and plots, fits.csv) from what is done.")
    private boolean collect;

    @Option(names = "--resume", description = "Resubmit the items neither done nor queued, with the batch's SLURM settings.")
    private boolean resume;

    @Option(names = "--wait", description = "Block until the batch's jobs have ended, then merge.")
    private boolean await;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        BatchPlan plan = BatchPlan.read(dir);
        if (!resume && !await && !collect) {
            JobsReport.of(dir).print(out);
            return 0;
        }
        try (OutputLock lock = OutputLock.acquire("batch folder", dir)) {
            return resume ? resubmit(plan, out) : await ? BatchFolder.awaitAndCollect(dir, SweepCommand.POLL_MS, out)
                    : BatchFolder.collect(dir, out);
        }
    }

    private int resubmit(BatchPlan plan, PrintWriter out) throws IOException {
        SlurmOptions options = SlurmOptions.of(dir).orElseThrow(() -> new InputException("--resume: " + dir
                + " is not a SLURM batch; run its command again with --resume"));
        return BatchFolder.submitAndReport(dir, plan, options, BatchFolder.toResubmit(dir, plan),
                SlurmCliOptions.launcher(), await, SweepCommand.POLL_MS, out);
    }
}
