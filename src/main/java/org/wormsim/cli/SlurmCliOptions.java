package org.wormsim.cli;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.batch.SlurmOptions;
import org.wormsim.batch.TaskLauncher;
import picocli.CommandLine.Option;

/** The options of a command that can run its items as a SLURM job array (docs/guides/cluster.md). */
final class SlurmCliOptions {
    @Option(names = "--slurm", description = "Submit the items as one SLURM job array (sbatch --array) instead of running them here.")
    boolean slurm;

    @Option(names = "--partition", paramLabel = "NAME", description = "SLURM partition (default: the cluster's).")
    private String partition;

    @Option(names = "--time-limit", paramLabel = "TIME", description = "Time limit per task, e.g. 30 or 1:00:00 (default: the partition's).")
    private String timeLimit;

    @Option(names = "--cpus-per-task", paramLabel = "N", defaultValue = "1", description = "CPUs per task (default ${DEFAULT-VALUE}).")
    private int cpus;

    @Option(names = "--mem-per-task", paramLabel = "SIZE", description = "Memory per task, e.g. 2G (default: the cluster's).")
    private String mem;

    @Option(names = "--sbatch-arg", paramLabel = "ARG", description = "Extra sbatch argument, e.g. --sbatch-arg=--qos=short (repeatable).")
    private List<String> extra = new ArrayList<>();

    @Option(names = "--items-per-task", paramLabel = "N", defaultValue = "0",
            description = "Items one array task runs in turn (default: one each, up to 1000 tasks an array).")
    private int itemsPerTask;

    @Option(names = "--wait", description = "With --slurm: block until the array has ended, then write the merged outputs.")
    boolean await;

    /** The validated settings; an error names the option. */
    SlurmOptions options() {
        return new SlurmOptions(partition, timeLimit, cpus, mem, extra, itemsPerTask);
    }

    int cpus() {
        return cpus;
    }

    /** The command that starts wormsim in a task: this JVM's java with this jar (or class path). */
    static List<String> launcher() {
        return TaskLauncher.of(Main.class);
    }
}
