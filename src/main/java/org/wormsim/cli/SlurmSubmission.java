package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import org.wormsim.base.Version;
import org.wormsim.batch.BatchFolder;
import org.wormsim.batch.BatchPlan;

/** The {@code --slurm} path of analyze and fit: their items as a plan, submitted as one array job. */
final class SlurmSubmission {
    private SlurmSubmission() {
    }

    /**
     * Writes the plan of {@code items} into {@code dir} and submits every item ({@code start}
     * FORCE) or those neither done nor queued; with {@code --wait}, waits and merges; {@code dir}
     * stays locked meanwhile.
     */
    static int submit(Path dir, String command, List<BatchPlan.PlanItem> items, BatchFolder.Start start,
            SlurmCliOptions slurm, PrintWriter out) throws IOException {
        org.wormsim.batch.SlurmOptions options = slurm.options();
        org.wormsim.batch.Slurm.requireInstalled();
        BatchPlan plan = new BatchPlan(command, Version.get(), items);
        try (org.wormsim.base.OutputLock lock = org.wormsim.base.OutputLock.acquire("--out", dir)) {
            BatchFolder.prepare(dir, plan, start);
            return run(dir, plan, start == BatchFolder.Start.FORCE, slurm, options, out);
        }
    }

    /** Submits the items of a prepared plan: all when forced, else those neither done nor queued. */
    static int run(Path dir, BatchPlan plan, boolean all, SlurmCliOptions slurm, org.wormsim.batch.SlurmOptions options,
            PrintWriter out) throws IOException {
        List<Integer> todo = all ? BatchFolder.pending(dir, plan, true) : BatchFolder.toResubmit(dir, plan);
        return BatchFolder.submitAndReport(dir, plan, options, todo, SlurmCliOptions.launcher(), slurm.await,
                SweepCommand.POLL_MS, out);
    }
}
