package org.wormsim.batch;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;

/**
 * The batch's items on a SLURM cluster through its own commands: one {@code sbatch --array} job
 * per submission, the items cut into shards ({@code batch/shards/N.json}), whose tasks each run
 * {@code wormsim task DIR --shards FILE INDEX} (the items of one shard, one after the other) in the submitting folder (relative paths in the items' command
 * lines mean what they meant to the user); {@code squeue} for what is pending or running. The
 * job ids of a batch folder and their shard files are kept in {@code batch/jobs.txt}.
 */
public final class Slurm {
    private static final String JOBS = "jobs.txt";
    private static final long COMMAND_TIMEOUT_S = 60;
    /** Most tasks in one array when the items per task are not given (SLURM's default MaxArraySize is 1001). */
    static final int MAX_TASKS = 1000;

    private Slurm() {
    }

    /** Fails with one line when SLURM's {@code sbatch} is not on the PATH. */
    public static void requireInstalled() {
        if (onPath("sbatch") == null || onPath("squeue") == null) {
            throw new InputException("--slurm: sbatch/squeue not found on PATH (SLURM is not installed here;"
                    + " scripts/slurm-localhost.sh sets up a one-node cluster)");
        }
    }

    static Path onPath(String name) {
        String path = System.getenv("PATH");
        for (String d : path == null ? new String[0] : path.split(File.pathSeparator)) {
            Path p = Path.of(d.isEmpty() ? "." : d, name);
            if (Files.isExecutable(p)) {
                return p;
            }
        }
        return null;
    }

    /**
     * Submits the items {@code indices} of the plan in {@code dir} as one array job, cut into shards
     * of {@link SlurmOptions#itemsPerTask()} items, one array task each; {@code launcher} is the
     * command that starts wormsim (java and its class path).
     */
    public static Submission submit(Path dir, BatchPlan plan, SlurmOptions options, List<Integer> indices,
            List<String> launcher) throws IOException {
        requireInstalled();
        if (indices.isEmpty()) {
            throw new IllegalArgumentException("nothing to submit");
        }
        Path batch = dir.toAbsolutePath().resolve(BatchPlan.FOLDER);
        Files.createDirectories(batch.resolve("logs"));
        int perTask = options.itemsPerTask() > 0 ? options.itemsPerTask() : (indices.size() + MAX_TASKS - 1) / MAX_TASKS;
        List<List<Integer>> shards = new ArrayList<>();
        for (int i = 0; i < indices.size(); i += perTask) {
            shards.add(List.copyOf(indices.subList(i, Math.min(indices.size(), i + perTask))));
        }
        Map<String, Path> before = submissions(dir);
        Path shardFile = batch.resolve("shards").resolve((before.size() + 1) + ".json");
        AtomicFile.writeJson(shardFile, shards);
        List<String> exec = new ArrayList<>(launcher);
        exec.addAll(List.of("task", dir.toAbsolutePath().toString(), "--shards", shardFile.toString()));
        StringBuilder sh = new StringBuilder("#!/bin/sh\n# written by wormsim: one array task per shard of batch items\nexec");
        for (String a : exec) {
            sh.append(' ').append(quote(a));
        }
        sh.append(" \"$SLURM_ARRAY_TASK_ID\"\n");
        Path script = batch.resolve("task.sh");
        AtomicFile.writeString(script, sh.toString());
        List<String> cmd = new ArrayList<>(List.of("sbatch", "--parsable", "--job-name=wormsim-" + plan.command(),
                "--array=0-" + (shards.size() - 1), "--output=" + batch.resolve("logs").resolve("slurm-%A_%a.out"),
                "--chdir=" + Path.of("").toAbsolutePath()));
        cmd.addAll(options.sbatchArgs());
        cmd.add(script.toString());
        String out = run(cmd).strip();
        String job = out.contains(";") ? out.substring(0, out.indexOf(';')) : out;
        if (!job.matches("\\d+")) {
            throw new InputException("sbatch: unexpected answer '" + out + "'");
        }
        StringBuilder jobs = new StringBuilder();
        before.forEach((j, f) -> jobs.append(j).append(' ').append(f.getFileName()).append('\n'));
        jobs.append(job).append(' ').append(shardFile.getFileName()).append('\n');
        AtomicFile.writeString(batch.resolve(JOBS), jobs.toString());
        options.write(dir);
        return new Submission(job, shards.size());
    }

    /** A submitted array job: its id and number of tasks. */
    public record Submission(String job, int tasks) {
    }

    /** The shards of a submission: array index → item indices. */
    public static List<List<Integer>> readShards(Path shardFile) {
        com.fasterxml.jackson.databind.JsonNode tree = org.wormsim.base.Json.readFile(shardFile);
        try {
            return org.wormsim.base.Json.mapper().convertValue(tree,
                    new com.fasterxml.jackson.core.type.TypeReference<List<List<Integer>>>() { });
        } catch (IllegalArgumentException e) {
            throw new InputException(shardFile + ": not a shard list (a JSON array of arrays of item indices)");
        }
    }

    /** The batch folder's submissions, oldest first: job id → its shard file. */
    static Map<String, Path> submissions(Path dir) throws IOException {
        Path batch = dir.resolve(BatchPlan.FOLDER);
        Path f = batch.resolve(JOBS);
        Map<String, Path> m = new LinkedHashMap<>();
        if (Files.isRegularFile(f)) {
            for (String l : Files.readAllLines(f)) {
                String[] p = l.strip().split(" ");
                if (p.length == 2) {
                    m.put(p[0], batch.resolve("shards").resolve(p[1]));
                }
            }
        }
        return m;
    }

    /**
     * Items of this batch folder's jobs whose array task {@code squeue} lists, by item index, with
     * the task's state (PENDING, RUNNING, …). Empty when the batch never went to SLURM.
     */
    public static Map<Integer, String> queued(Path dir) throws IOException {
        Map<String, Path> subs = submissions(dir);
        Map<Integer, String> q = new LinkedHashMap<>();
        if (subs.isEmpty()) {
            return q;
        }
        requireInstalled();
        Map<String, List<List<Integer>>> shards = new LinkedHashMap<>();
        for (String line : run(List.of("squeue", "-h", "-r", "-o", "%i %T")).split("\n")) {
            String[] f = line.strip().split("\\s+");
            int us = f[0].indexOf('_');
            if (f.length != 2 || us <= 0 || !subs.containsKey(f[0].substring(0, us))) {
                continue;
            }
            String jobId = f[0].substring(0, us);
            List<List<Integer>> sh = shards.computeIfAbsent(jobId, j -> readShards(subs.get(j)));
            String idx = f[0].substring(us + 1);
            List<Integer> tasks = idx.matches("\\d+") ? List.of(Integer.parseInt(idx))
                    : parseArraySpec(idx.replace("[", "").replace("]", "").replaceAll("%\\d+", ""));
            for (int t : tasks) {
                if (t < sh.size()) {
                    for (int item : sh.get(t)) {
                        q.put(item, f[1]);
                    }
                }
            }
        }
        return q;
    }

    /** Blocks until none of the batch folder's jobs is pending or running, polling {@code squeue}. */
    public static void await(Path dir, long pollMs) throws IOException {
        while (!queued(dir).isEmpty()) {
            try {
                Thread.sleep(pollMs);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new InputException("interrupted while waiting for the SLURM jobs of " + dir);
            }
        }
    }

    /** Indices as SLURM's array syntax, runs of consecutive indices as ranges: {@code 0-3,5,7-8}. */
    static String arraySpec(List<Integer> indices) {
        List<Integer> s = indices.stream().sorted().distinct().toList();
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < s.size(); i++) {
            int j = i;
            while (j + 1 < s.size() && s.get(j + 1) == s.get(j) + 1) {
                j++;
            }
            b.append(b.length() > 0 ? "," : "").append(s.get(i));
            if (j > i) {
                b.append('-').append(s.get(j));
            }
            i = j;
        }
        return b.toString();
    }

    static List<Integer> parseArraySpec(String spec) {
        List<Integer> out = new ArrayList<>();
        for (String part : spec.split(",")) {
            String[] r = part.split("-");
            int lo = Integer.parseInt(r[0].strip());
            int hi = r.length > 1 ? Integer.parseInt(r[1].strip()) : lo;
            for (int i = lo; i <= hi; i++) {
                out.add(i);
            }
        }
        return out;
    }

    private static String quote(String s) {
        return "'" + s.replace("'", "'\\''") + "'";
    }

    private static String run(List<String> cmd) throws IOException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(false).start();
        p.getOutputStream().close();
        byte[] out = p.getInputStream().readAllBytes();
        byte[] err = p.getErrorStream().readAllBytes();
        try {
            if (!p.waitFor(COMMAND_TIMEOUT_S, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new InputException(cmd.get(0) + ": no answer in " + COMMAND_TIMEOUT_S + " s");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InputException(cmd.get(0) + ": interrupted");
        }
        if (p.exitValue() != 0) {
            String e = new String(err, StandardCharsets.UTF_8).strip().replace('\n', ' ');
            throw new InputException(cmd.get(0) + " failed (exit " + p.exitValue() + "): " + e);
        }
        return new String(out, StandardCharsets.UTF_8);
    }
}
