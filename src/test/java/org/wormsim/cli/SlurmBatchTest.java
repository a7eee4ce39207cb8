package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.TestEnvironment;

/**
 * {@code --slurm} against a real SLURM cluster on this machine ({@code scripts/slurm-localhost.sh},
 * started by {@code .ci/run}): the array's outputs are those of the same batch run here, a task
 * cancelled midway leaves nothing half-written, and a resubmission runs exactly the items missing.
 * A cluster that stops scheduling fails a test after five minutes instead of hanging the build.
 */
@org.junit.jupiter.api.Timeout(300)
class SlurmBatchTest {
    @TempDir
    Path dir;

    @BeforeEach
    void needsSlurm() throws Exception {
        TestEnvironment.require(clusterUp(), "no SLURM cluster: sbatch missing or no idle node in sinfo;"
                + " bash scripts/slurm-localhost.sh starts one on localhost");
    }

    static boolean clusterUp() throws Exception {
        try {
            Process p = new ProcessBuilder("sinfo", "-h", "-o", "%t").redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes());
            return p.waitFor() == 0 && out.matches("(?s).*\\b(idle|mix|alloc)\\b.*");
        } catch (java.io.IOException e) {
            return false;
        }
    }

    private Path spec(String name, String json) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, json);
        return f;
    }

    @Test
    void aSweepOfEightRunsOnSlurmGivesTheSameTableAsRunHere() throws Exception {
        Path spec = Path.of("docs/examples/sweep-8.json");
        CliRun here = CliRun.of("sweep", spec.toString(), "--out", dir.resolve("here").toString());
        assertEquals(0, here.exit(), here.err());
        CliRun slurm = CliRun.of("sweep", spec.toString(), "--out", dir.resolve("slurm").toString(), "--slurm",
                "--items-per-task", "4", "--wait");
        assertEquals(0, slurm.exit(), slurm.out() + slurm.err());
        assertTrue(slurm.out().contains("8 of 8 items (0-7) in 2 array tasks"), slurm.out());
        assertTrue(slurm.out().contains("8 items: 8 done"), slurm.out());
        assertEquals(Files.readString(dir.resolve("here/sweep.csv")), Files.readString(dir.resolve("slurm/sweep.csv")));
        assertEquals(9, Files.readAllLines(dir.resolve("slurm/sweep.csv")).size(), "8 runs and the header");
        CliRun jobs = CliRun.of("jobs", dir.resolve("slurm").toString());
        assertEquals(0, jobs.exit(), jobs.err());
        assertTrue(jobs.out().contains("run-0007  done"), jobs.out());
    }

    @Test
    void aBatchOfTheSharedClipsOnSlurmGivesTheSameCentreLineFilesAsHere() throws Exception {
        List<String> clips = List.of(AnalyzeCommandTest.TIERPSY.toString(), AnalyzeCommandTest.BROEKMANS.toString(),
                AnalyzeCommandTest.WORMPOSE.toString());
        List<String> here = new ArrayList<>(List.of("analyze"));
        here.addAll(clips);
        here.addAll(List.of("--fps", "25", "--frames", "0:4", "--out", dir.resolve("here").toString()));
        CliRun h = CliRun.of(here.toArray(String[]::new));
        assertEquals(0, h.exit(), h.err());
        List<String> onSlurm = new ArrayList<>(here.subList(0, here.size() - 1));
        onSlurm.addAll(List.of(dir.resolve("slurm").toString(), "--slurm", "--wait"));
        CliRun s = CliRun.of(onSlurm.toArray(String[]::new));
        assertEquals(0, s.exit(), s.out() + s.err());
        for (String body : List.of("test.body.txt", "Video_S1_omega_turn.body.txt", "frames.body.txt")) {
            assertEquals(Files.readString(dir.resolve("here").resolve(body)), Files.readString(dir.resolve("slurm").resolve(body)),
                    body);
        }
    }

    @Test
    void aTaskCancelledMidwayLeavesNoHalfWrittenOutputAndResumeRunsExactlyTheMissing() throws Exception {
        // 6 simulated seconds on the 3D engine: about a second of work per task (idle machine), time to cancel one midway
        Path spec = spec("three.json", "{\"seconds\": 6, \"design\": \"grid\", \"parameters\": {\"cpg.intervalMs\":"
                + " [120, 150, 180]}}");
        Path out = dir.resolve("cancel");
        CliRun sub = CliRun.of("sweep", spec.toString(), "--engine", "ode", "--out", out.toString(), "--slurm");
        assertEquals(0, sub.exit(), sub.out() + sub.err());
        Matcher job = Pattern.compile("submitted SLURM job (\\d+)").matcher(sub.out());
        assertTrue(job.find(), sub.out());
        Path running = out.resolve("batch/running");
        long deadline = System.nanoTime() + 120_000_000_000L;
        String victim = null;
        while (victim == null && System.nanoTime() < deadline) {
            if (Files.isDirectory(running)) {
                try (Stream<Path> s = Files.list(running)) {
                    victim = s.map(p -> p.getFileName().toString()).filter(n -> !n.startsWith(".")).findFirst().orElse(null);
                }
            }
            Thread.sleep(50);
        }
        assertTrue(victim != null, "no task started");
        Thread.sleep(200);
        assertEquals(0, new ProcessBuilder("scancel", job.group(1)).inheritIO().start().waitFor());
        org.wormsim.batch.Slurm.await(out, 200);

        CliRun jobs = CliRun.of("jobs", out.toString());
        List<String> killed = jobs.out().lines().filter(l -> l.matches("run-\\d+  killed .*")).map(l -> l.substring(0, 8))
                .toList();
        assertFalse(killed.isEmpty(), "no task was cancelled midway: " + jobs.out());
        Map<String, Long> done = new LinkedHashMap<>();
        List<Integer> missing = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            String id = "run-000" + i;
            Path run = out.resolve("runs").resolve(id);
            boolean finished = Files.exists(out.resolve("batch/status/" + id + ".json"));
            assertEquals(finished, Files.isDirectory(run), id + ": a run folder exists exactly when the run finished");
            if (finished) {
                assertTrue(Files.isRegularFile(run.resolve("run.json")), id);
                done.put(id, Files.getLastModifiedTime(run.resolve("run.json")).toMillis());
            } else {
                missing.add(i);
            }
        }
        for (String k : killed) {
            assertTrue(missing.contains(Integer.parseInt(k.substring(4))), k + " killed, so not done");
        }
        try (Stream<Path> s = Files.isDirectory(out.resolve("runs")) ? Files.walk(out.resolve("runs")) : Stream.empty()) {
            for (Path p : s.filter(Files::isRegularFile).toList()) {
                Path rel = out.resolve("runs").relativize(p);
                boolean hidden = rel.getName(0).toString().startsWith(".") || p.getFileName().toString().startsWith(".");
                assertTrue(hidden || done.containsKey(rel.getName(0).toString()), "visible output of an unfinished run: " + rel);
            }
        }

        CliRun resumed = CliRun.of("jobs", out.toString(), "--resume", "--wait");
        assertEquals(0, resumed.exit(), resumed.out() + resumed.err());
        String expected = missing.size() + " of 3 items (" + org.wormsim.batch.BatchTestAccess.arraySpec(missing) + ")";
        assertTrue(resumed.out().contains(expected), expected + " in " + resumed.out());
        assertTrue(resumed.out().contains("3 items: 3 done"), resumed.out());
        for (Map.Entry<String, Long> e : done.entrySet()) {
            assertEquals(e.getValue(), Files.getLastModifiedTime(out.resolve("runs").resolve(e.getKey()).resolve("run.json"))
                    .toMillis(), e.getKey() + " was not run again");
        }
        assertEquals(4, Files.readAllLines(out.resolve("sweep.csv")).size());
    }

    @Test
    void fitOnSlurmIsOneIndependentFitPerTarget() throws Exception {
        Path slow = dir.resolve("slow.json");
        Files.writeString(slow, Files.readString(Path.of("data/targets/n2-forward-speed.json")).replace("\"mean\": 142",
                "\"mean\": 100"));
        Path out = dir.resolve("fits");
        CliRun r = CliRun.of("fit", "--target", "data/targets/n2-forward-speed.json", "--target", slow.toString(),
                "--out", out.toString(), "--no-default-free", "--free", "cpg.intervalMs=80:200", "--seconds", "2",
                "--warmup", "0.5", "--evaluations", "4", "--slurm", "--wait");
        assertEquals(0, r.exit(), r.out() + r.err());
        for (String fit : List.of("n2-forward-speed", "slow")) {
            assertTrue(Files.isRegularFile(out.resolve(fit).resolve("fitted.json")), fit);
            String targets = Files.readString(out.resolve(fit).resolve("fit.json"));
            assertEquals(1, Pattern.compile("\"description\"").matcher(targets).results().count(), fit + " fits one target");
        }
        List<String> table = Files.readAllLines(out.resolve("fits.csv"));
        assertEquals(3, table.size());
        assertTrue(table.get(1).startsWith("n2-forward-speed,done,") && table.get(2).startsWith("slow,done,"), table.toString());
    }
}
