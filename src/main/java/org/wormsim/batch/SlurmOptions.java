package org.wormsim.batch;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.InputException;

/**
 * How a batch's array job is submitted: partition (null: the cluster's default), time limit per
 * task (SLURM's {@code [D-]HH:MM:SS} or minutes), CPUs and memory per task, extra {@code sbatch}
 * arguments. Validated on construction; an error names the option.
 *
 * @param partition SLURM partition, or empty (null is taken as empty)
 * @param timeLimit time limit per task in SLURM's syntax, or empty (the partition's)
 * @param cpusPerTask CPUs per task, ≥ 1
 * @param memPerTask memory per task in SLURM's syntax (e.g. {@code 2G}), or empty
 * @param extraArgs further {@code sbatch} arguments, passed as they are
 * @param itemsPerTask items one array task runs one after the other; 0: one each, up to
 *     1000 tasks an array
 */
public record SlurmOptions(String partition, String timeLimit, int cpusPerTask, String memPerTask, List<String> extraArgs,
        int itemsPerTask) {
    public SlurmOptions {
        if (itemsPerTask < 0) {
            throw new InputException("--items-per-task: must be >= 1, got " + itemsPerTask);
        }
        extraArgs = List.copyOf(extraArgs == null ? List.of() : extraArgs);
        partition = partition == null ? "" : partition;
        timeLimit = timeLimit == null ? "" : timeLimit;
        memPerTask = memPerTask == null ? "" : memPerTask;
        if (cpusPerTask < 1) {
            throw new InputException("--cpus-per-task: must be >= 1, got " + cpusPerTask);
        }
        if (!timeLimit.isEmpty() && !timeLimit.matches("(\\d+-)?\\d+(:\\d{1,2}){0,2}")) {
            throw new InputException("--time-limit: expected minutes, MM:SS, HH:MM:SS or D-HH:MM:SS, got " + timeLimit);
        }
        if (!memPerTask.isEmpty() && !memPerTask.matches("\\d+[KMGT]?")) {
            throw new InputException("--mem-per-task: expected a size such as 2000M or 4G, got " + memPerTask);
        }
        if (!partition.isEmpty() && !partition.matches("[A-Za-z0-9_.-]+")) {
            throw new InputException("--partition: not a partition name: " + partition);
        }
    }

    private static final String FILE = "slurm.json";

    /** The settings of a batch folder's last submission, if it went to SLURM. */
    public static java.util.Optional<SlurmOptions> of(java.nio.file.Path dir) {
        java.nio.file.Path f = dir.resolve(BatchPlan.FOLDER).resolve(FILE);
        if (!java.nio.file.Files.isRegularFile(f)) {
            return java.util.Optional.empty();
        }
        try {
            return java.util.Optional.of(org.wormsim.base.Json.mapper().readValue(f.toFile(), SlurmOptions.class));
        } catch (java.io.IOException e) {
            throw new InputException(f + ": unreadable SLURM settings: " + e.getMessage());
        }
    }

    void write(java.nio.file.Path dir) throws java.io.IOException {
        org.wormsim.base.AtomicFile.writeJson(dir.resolve(BatchPlan.FOLDER).resolve(FILE), this);
    }

    /** The {@code sbatch} arguments these options give. */
    List<String> sbatchArgs() {
        List<String> a = new ArrayList<>();
        if (!partition.isEmpty()) {
            a.add("--partition=" + partition);
        }
        if (!timeLimit.isEmpty()) {
            a.add("--time=" + timeLimit);
        }
        a.add("--cpus-per-task=" + cpusPerTask);
        if (!memPerTask.isEmpty()) {
            a.add("--mem=" + memPerTask);
        }
        a.addAll(extraArgs);
        return a;
    }
}
