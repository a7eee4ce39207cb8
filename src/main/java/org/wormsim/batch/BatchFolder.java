package org.wormsim.batch;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.sim.ProgressListener;

/**
 * A batch folder's life: its plan written (a folder holding another batch is refused unless
 * forced, the same batch needs {@code --resume} or {@code --force}), the items still to do, and
 * their run, here on several threads or on SLURM as one array job.
 */
public final class BatchFolder {
    /** What to do with a folder that already holds outputs. */
    public enum Start {
        /** A new batch: the folder must be empty or hold no plan. */
        FRESH,
        /** Complete the folder's batch: run what is missing or failed. */
        RESUME,
        /** Redo every item. */
        FORCE
    }

    private BatchFolder() {
    }

    /** Checks {@code dir} against {@code start} and writes the plan; FORCE forgets every item's earlier status. */
    public static void prepare(Path dir, BatchPlan plan, Start start) throws IOException {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new InputException("--out " + dir + ": exists and is not a directory");
        }
        if (BatchPlan.exists(dir)) {
            BatchPlan before = BatchPlan.read(dir);
            if (!before.sameItems(plan) && start != Start.FORCE) {
                throw new InputException("--out " + dir + ": holds another batch (" + BatchPlan.file(dir)
                        + " differs); --force replaces it");
            }
            if (start == Start.FRESH) {
                throw new InputException("--out " + dir + ": holds this batch already; --resume runs what is missing"
                        + " or failed, --force redoes it all");
            }
        } else if (start == Start.FRESH && Files.isDirectory(dir)) {
            try (Stream<Path> s = Files.list(dir)) {
                if (s.findAny().isPresent()) {
                    throw new InputException("--out " + dir + ": directory is not empty (use --force to overwrite)");
                }
            }
        } else if (start == Start.RESUME) {
            throw new InputException("--resume: " + dir + " holds no batch to resume (" + BatchPlan.file(dir) + ")");
        }
        if (start == Start.FORCE) {
            AtomicFile.deleteTree(dir.resolve(BatchPlan.FOLDER).resolve("status"));
            AtomicFile.deleteTree(dir.resolve(BatchPlan.FOLDER).resolve("running"));
        }
        plan.write(dir);
    }

    /** Indices of the items to run: all when forced, else those not done. */
    public static List<Integer> pending(Path dir, BatchPlan plan, boolean force) {
        List<Integer> todo = new ArrayList<>();
        for (int i = 0; i < plan.items().size(); i++) {
            if (force || !item(dir, plan, i, null).upToDate()) {
                todo.add(i);
            }
        }
        return todo;
    }

    /** Runs items {@code indices} of the plan here, {@code threads} at a time, and prints the summary. */
    public static BatchSummary runHere(Path dir, BatchPlan plan, List<Integer> indices, CommandRunner runner, int threads,
            String noun, PrintWriter out, PrintWriter err, ProgressListener progress) {
        List<BatchItem> items = new ArrayList<>();
        for (int i : indices) {
            items.add(item(dir, plan, i, runner));
        }
        BatchSummary s = new BatchRunner(out, err, progress).run(items, BatchRunner.Mode.FORCE, threads);
        int skipped = plan.items().size() - indices.size();
        List<BatchSummary.Failure> failures = s.failures();
        BatchSummary all = new BatchSummary(plan.items().size(), skipped, failures);
        all.print(out, noun);
        return all;
    }

    /** Runs the items of shard {@code task} of {@code shardFile}, one after the other: the body of a SLURM array task. */
    public static int runTask(Path dir, Path shardFile, int task, CommandRunner runner, PrintWriter out, PrintWriter err) {
        BatchPlan plan = BatchPlan.read(dir);
        List<List<Integer>> shards = Slurm.readShards(shardFile);
        if (task < 0 || task >= shards.size()) {
            throw new InputException("task " + task + ": " + shardFile + " has shards 0-" + (shards.size() - 1));
        }
        String note = "job " + System.getenv().getOrDefault("SLURM_ARRAY_JOB_ID", "?") + "_" + task + " on "
                + System.getenv().getOrDefault("SLURMD_NODENAME", "this machine");
        List<BatchItem> items = new ArrayList<>();
        for (int i : shards.get(task)) {
            if (i < 0 || i >= plan.items().size()) {
                throw new InputException(shardFile + ": item " + i + " is not in the plan of " + dir);
            }
            items.add(new CommandItem(dir, plan.items().get(i), runner, note));
        }
        return new BatchRunner(out, err, ProgressListener.NONE).run(items, BatchRunner.Mode.FORCE, 1).exitCode();
    }

    /** Submits items {@code indices} as one array job with {@code options}. */
    public static Slurm.Submission submit(Path dir, BatchPlan plan, SlurmOptions options, List<Integer> indices,
            List<String> launcher) throws IOException {
        for (int i : indices) {
            new Ledger(dir).clear(plan.items().get(i).id());
        }
        return Slurm.submit(dir, plan, options, indices, launcher);
    }

    /**
     * Submits items {@code indices} of {@code plan} with {@code options} as one array job and
     * prints the job; with {@code wait}, blocks until it has ended, writes the merged outputs and
     * returns 0 when every item is done, 1 otherwise.
     */
    public static int submitAndReport(Path dir, BatchPlan plan, SlurmOptions options, List<Integer> indices,
            List<String> launcher, boolean wait, long pollMs, PrintWriter out) throws IOException {
        plan.write(dir);
        if (indices.isEmpty()) {
            out.println("nothing to submit: every item of " + dir + " is done");
            out.flush();
            return wait ? collect(dir, out) : 0;
        }
        Slurm.Submission job = submit(dir, plan, options, indices, launcher);
        out.println("submitted SLURM job " + job.job() + ": " + indices.size() + " of " + plan.items().size() + " items ("
                + Slurm.arraySpec(indices) + ") in " + job.tasks() + " array task" + (job.tasks() == 1 ? "" : "s") + " -> "
                + dir + (wait ? "" : "; 'wormsim jobs " + dir
                + "' shows progress, 'wormsim jobs " + dir + " --collect' merges"));
        out.flush();
        if (!wait) {
            return 0;
        }
        Slurm.await(dir, pollMs);
        return collect(dir, out);
    }

    /**
     * Prints every item's state and writes the merged outputs from what is done; 0 when every
     * item is done and merged, 1 when some failed, were killed, are corrupt or still to run.
     */
    public static int collect(Path dir, PrintWriter out) throws IOException {
        JobsReport r = JobsReport.of(dir);
        r.print(out);
        BatchMerge.Merged merged = BatchMerge.write(dir);
        if (!merged.text().isEmpty()) {
            out.println(merged.text());
        }
        if (!r.finished()) {
            out.println("some items are still queued: 'wormsim jobs " + dir + " --collect' again when they end");
        } else if (!r.allDone()) {
            out.println("'wormsim jobs " + dir + " --resume' runs the items not done");
        }
        out.flush();
        return r.allDone() && merged.complete() ? 0 : BatchSummary.EXIT_PARTIAL;
    }

    /**
     * Writes the merged outputs after a local run and prints their report; the run's exit code, or
     * {@link BatchSummary#EXIT_PARTIAL} when some item's result could not be merged.
     */
    public static int merge(Path dir, BatchSummary run, PrintWriter out) throws IOException {
        BatchMerge.Merged merged = BatchMerge.write(dir);
        out.println(merged.text());
        out.flush();
        return merged.complete() ? run.exitCode() : BatchSummary.EXIT_PARTIAL;
    }

    /** Blocks until none of the folder's SLURM jobs is pending or running, then {@link #collect}s. */
    public static int awaitAndCollect(Path dir, long pollMs, PrintWriter out) throws IOException {
        Slurm.await(dir, pollMs);
        return collect(dir, out);
    }

    /** Items neither done nor queued on SLURM: what a resubmission runs. */
    public static List<Integer> toResubmit(Path dir, BatchPlan plan) throws IOException {
        java.util.Map<Integer, String> queued = Slurm.queued(dir);
        List<Integer> todo = new ArrayList<>();
        for (int i : pending(dir, plan, false)) {
            if (!queued.containsKey(i)) {
                todo.add(i);
            }
        }
        return todo;
    }

    private static CommandItem item(Path dir, BatchPlan plan, int i, CommandRunner runner) {
        return new CommandItem(dir, plan.items().get(i), runner, "local");
    }
}
