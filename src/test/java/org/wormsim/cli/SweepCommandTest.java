package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SweepCommandTest {
    /** The example: two CPG intervals by two lateral Coulomb coefficients, on the paper's (Coulomb) model. */
    static final String GRID = "{\"seconds\": 1.5, \"design\": \"grid\", \"parameters\": {\"cpg.intervalMs\": [120, 150],"
            + " \"environment.friction.lateral\": [3, 10]}}";

    @TempDir
    Path dir;

    private Path spec(String json) throws Exception {
        Path f = dir.resolve("spec-" + Integer.toHexString(json.hashCode()) + ".json");
        Files.writeString(f, json);
        return f;
    }

    @Test
    void aGridSweepWritesARunFolderPerPointTheTableAndPlotsWhateverTheThreads() throws Exception {
        Path spec = spec(GRID);
        CliRun one = CliRun.of("sweep", spec.toString(), "--preset", "paper", "--out", dir.resolve("one").toString(),
                "--threads", "1");
        assertEquals(0, one.exit(), one.err());
        CliRun two = CliRun.of("sweep", spec.toString(), "--preset", "paper", "--out", dir.resolve("two").toString(),
                "--threads", "2");
        assertEquals(0, two.exit(), two.err());
        assertTrue(one.out().contains("4 of 4 runs done, 0 failed"), one.out());
        byte[] csv = Files.readAllBytes(dir.resolve("one/sweep.csv"));
        assertEquals(new String(csv), Files.readString(dir.resolve("two/sweep.csv")));
        List<String> lines = Files.readAllLines(dir.resolve("one/sweep.csv"));
        assertEquals(5, lines.size());
        assertTrue(lines.get(0).startsWith("run,status,cpg.intervalMs,environment.friction.lateral,"), lines.get(0));
        assertTrue(lines.get(3).startsWith("run-0002,done,150.0,3.0,"), lines.get(3));
        assertTrue(Files.isRegularFile(dir.resolve("one/plots/frequency_hz-vs-cpg.intervalMs.png")));
        // each run is the simulation simulate makes of the same model and values
        Path single = dir.resolve("single");
        CliRun s = CliRun.of("simulate", "--preset", "paper", "--set", "cpg.intervalMs=150", "--set",
                "environment.friction.lateral=3", "--seconds", "1.5", "--quiet", "--out", single.toString());
        assertEquals(0, s.exit(), s.err());
        for (String f : List.of("config.json", "worm.skeleton.csv", "worm.summary.csv")) {
            assertEquals(Files.readString(single.resolve(f)), Files.readString(dir.resolve("one/runs/run-0002/" + f)), f);
        }
    }

    @Test
    void resumeRunsOnlyWhatIsMissingAndAFolderHoldingTheSweepNeedsResumeOrForce() throws Exception {
        Path spec = spec("{\"seconds\": 1, \"design\": \"lhs\", \"samples\": 3, \"seed\": 2,"
                + " \"parameters\": {\"cpg.intervalMs\": {\"lo\": 110, \"hi\": 160}}}");
        Path out = dir.resolve("s");
        assertEquals(0, CliRun.of("sweep", spec.toString(), "--out", out.toString()).exit());
        CliRun again = CliRun.of("sweep", spec.toString(), "--out", out.toString());
        assertEquals(2, again.exit());
        assertTrue(again.err().contains("--resume"), again.err());
        assertEquals(1, again.errLines());
        long kept = Files.getLastModifiedTime(out.resolve("runs/run-0000/run.json")).toMillis();
        org.wormsim.base.AtomicFile.deleteTree(out.resolve("runs/run-0001"));
        Files.delete(out.resolve("batch/status/run-0001.json"));
        CliRun resumed = CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume");
        assertEquals(0, resumed.exit(), resumed.err());
        assertTrue(resumed.out().contains("run-0001: done"), resumed.out());
        assertFalse(resumed.out().contains("run-0000: done"), resumed.out());
        assertEquals(kept, Files.getLastModifiedTime(out.resolve("runs/run-0000/run.json")).toMillis());
        assertTrue(Files.isRegularFile(out.resolve("runs/run-0001/run.json")));

        Path other = spec("{\"seconds\": 1, \"parameters\": {\"cpg.intervalMs\": [130]}}");
        CliRun another = CliRun.of("sweep", other.toString(), "--out", out.toString(), "--resume");
        assertEquals(2, another.exit(), "another sweep is not resumed into this folder");
        assertTrue(another.err().contains("--force"), another.err());
        CliRun replaced = CliRun.of("sweep", other.toString(), "--out", out.toString(), "--force");
        assertEquals(0, replaced.exit(), replaced.err());
        try (java.util.stream.Stream<Path> runs = Files.list(out.resolve("runs"))) {
            assertEquals(List.of("run-0000"), runs.map(p -> p.getFileName().toString()).toList(), "the old runs are gone");
        }
        assertEquals(2, Files.readAllLines(out.resolve("sweep.csv")).size());
    }

    @Test
    void specValuesOutsideWhatSimulateAcceptsAreRefusedNamingFileKeyAndRangeBeforeAnyFolder() throws Exception {
        String[][] cases = {
            {"{\"seconds\": 1e308, \"parameters\": {\"cpg.intervalMs\": [120]}}", ": seconds: ", "<= 86400"},
            {"{\"seconds\": 1, \"fps\": 1e9, \"parameters\": {\"cpg.intervalMs\": [120]}}", ": fps: ", "<= "},
            {"{\"seconds\": 1, \"fps\": 0, \"parameters\": {\"cpg.intervalMs\": [120]}}", ": fps: ", "> 0"},
            {"{\"seconds\": 1, \"design\": \"random\", \"samples\": 2, \"parameters\": {\"cpg.intervalMs\":"
                + " {\"lo\": -1e308, \"hi\": 150}}}", ": parameters.cpg.intervalMs: ", "out of bounds"},
        };
        for (String[] c : cases) {
            Path spec = spec(c[0]);
            Path out = dir.resolve("refused");
            CliRun r = CliRun.of("sweep", spec.toString(), "--out", out.toString());
            assertEquals(2, r.exit(), c[0] + ": " + r.out() + r.err());
            assertEquals(1, r.errLines(), r.err());
            assertTrue(r.err().startsWith("wormsim: " + spec + c[1]), c[1] + " named in: " + r.err());
            assertTrue(r.err().contains(c[2]), c[2] + " in: " + r.err());
            assertFalse(Files.exists(out), "no folder written for " + c[0]);
        }
    }

    @Test
    void aCorruptStatusOrResultIsReportedNamedKeptInTheTableAndRedoneByResume() throws Exception {
        Path spec = spec("{\"seconds\": 0.5, \"parameters\": {\"cpg.intervalMs\": [120, 140, 160]}}");
        Path out = dir.resolve("s");
        assertEquals(0, CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--threads", "2").exit());
        Path status = out.resolve("batch/status/run-0001.json");
        String json = Files.readString(status);
        Files.writeString(status, json.substring(0, json.length() / 2));
        Files.writeString(out.resolve("runs/run-0002/worm.summary.csv"), "garbage\n");

        CliRun jobs = CliRun.of("jobs", out.toString());
        assertEquals(0, jobs.exit(), jobs.err());
        assertTrue(jobs.out().matches("(?s).*run-0001  corrupt  corrupt status file " + java.util.regex.Pattern.quote(
                status.toString()) + ".*"), jobs.out());
        CliRun collect = CliRun.of("jobs", out.toString(), "--collect");
        assertEquals(1, collect.exit(), "a run that cannot be trusted is not a complete merge: " + collect.out());
        assertTrue(collect.out().contains("NOT MERGED run-0001 (corrupt: corrupt status file " + status), collect.out());
        assertTrue(collect.out().contains("NOT MERGED run-0002 (corrupt: done, but its result cannot be read: "
                + out.resolve("runs/run-0002/worm.summary.csv")), collect.out());
        List<String> rows = Files.readAllLines(out.resolve("sweep.csv"));
        assertEquals(4, rows.size(), "no run dropped from the table");
        assertTrue(rows.get(2).startsWith("run-0001,corrupt,140.0"), rows.get(2));
        assertTrue(rows.get(3).startsWith("run-0002,corrupt,160.0"), rows.get(3));

        CliRun resumed = CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume");
        assertEquals(0, resumed.exit(), resumed.out() + resumed.err());
        assertTrue(resumed.out().contains("run-0001: done"), resumed.out());
        assertTrue(resumed.out().contains("run-0002: done"), "the run whose result was unreadable: " + resumed.out());
        assertFalse(resumed.out().contains("run-0000: done"), resumed.out());
        assertTrue(Files.readAllLines(out.resolve("sweep.csv")).get(2).startsWith("run-0001,done,140.0"));
        assertTrue(Files.readAllLines(out.resolve("sweep.csv")).get(3).startsWith("run-0002,done,160.0"));
    }

    @Test
    void aSecondResumeOfAFolderBeingWrittenIsRefusedInOneLineNamingTheHolderAndTheFirstFinishes() throws Exception {
        Path spec = spec("{\"seconds\": 1, \"parameters\": {\"cpg.intervalMs\": [110, 120, 130, 140, 150, 160]}}");
        Path out = dir.resolve("s");
        assertEquals(0, CliRun.of("sweep", spec.toString(), "--out", out.toString()).exit());
        org.wormsim.base.AtomicFile.deleteTree(out.resolve("batch/status"));
        Path lock = dir.resolve(".s.lock");
        java.util.concurrent.CompletableFuture<CliRun> first = java.util.concurrent.CompletableFuture.supplyAsync(
                () -> CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume", "--threads", "1"));
        long until = System.nanoTime() + 60_000_000_000L;
        while (!Files.exists(lock) && !first.isDone() && System.nanoTime() < until) {
            Thread.sleep(2);
        }
        assertTrue(Files.exists(lock), "the first resume holds the lock while it runs");

        CliRun second = CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume");

        assertEquals(2, second.exit(), second.out() + second.err());
        assertEquals(1, second.errLines(), second.err());
        assertTrue(second.err().startsWith("wormsim: --out " + out + ": being written by process "
                + ProcessHandle.current().pid()), second.err());
        assertEquals("", second.out());
        CliRun done = first.get(120, java.util.concurrent.TimeUnit.SECONDS);
        assertEquals(0, done.exit(), done.err());
        assertTrue(done.out().contains("6 of 6 runs done, 0 failed"), done.out());
        assertFalse(Files.exists(lock), "released when the sweep ends");
        assertEquals(0, CliRun.of("jobs", out.toString(), "--collect").exit());
    }

    @Test
    void aCopiedSweepFolderResumesAndCollectsWhereItIsNow() throws Exception {
        Path spec = spec("{\"seconds\": 0.5, \"parameters\": {\"cpg.intervalMs\": [120, 150]}}");
        Path first = dir.resolve("first");
        assertEquals(0, CliRun.of("sweep", spec.toString(), "--out", first.toString()).exit());
        String plan = Files.readString(first.resolve("batch/plan.json"));
        assertFalse(plan.contains(first.toAbsolutePath().toString()), "no absolute path into the folder: " + plan);
        Files.delete(first.resolve("batch/status/run-0001.json"));
        org.wormsim.base.AtomicFile.deleteTree(first.resolve("runs/run-0001"));
        Path copy = Files.createDirectories(dir.resolve("elsewhere")).resolve("copy");
        try (java.util.stream.Stream<Path> w = Files.walk(first)) {
            for (Path p : w.toList()) {
                Files.copy(p, copy.resolve(first.relativize(p).toString()));
            }
        }
        org.wormsim.base.AtomicFile.deleteTree(first);

        CliRun resumed = CliRun.of("sweep", spec.toString(), "--out", copy.toString(), "--resume");

        assertEquals(0, resumed.exit(), resumed.out() + resumed.err());
        assertTrue(resumed.out().contains("run-0001: done -> " + copy.resolve("runs/run-0001")), resumed.out());
        assertFalse(resumed.out().contains("run-0000: done"), resumed.out());
        assertTrue(Files.isRegularFile(copy.resolve("runs/run-0001/worm.summary.csv")));
        assertFalse(Files.exists(first), "nothing written where the folder was");
        CliRun collected = CliRun.of("jobs", copy.toString(), "--collect");
        assertEquals(0, collected.exit(), collected.out());
        assertTrue(Files.readAllLines(copy.resolve("sweep.csv")).get(2).startsWith("run-0001,done,150.0"));
    }

    @Test
    void aPlanWrittenWithAbsolutePathsStillResumesInPlace() throws Exception {
        Path spec = spec("{\"seconds\": 0.5, \"parameters\": {\"cpg.intervalMs\": [120, 150]}}");
        Path out = dir.resolve("old");
        assertEquals(0, CliRun.of("sweep", spec.toString(), "--out", out.toString()).exit());
        Path planFile = out.resolve("batch/plan.json");
        com.fasterxml.jackson.databind.node.ObjectNode plan = (com.fasterxml.jackson.databind.node.ObjectNode)
                org.wormsim.base.Json.mapper().readTree(planFile.toFile());
        Path abs = out.toAbsolutePath().normalize();
        for (com.fasterxml.jackson.databind.JsonNode item : plan.path("items")) {
            com.fasterxml.jackson.databind.node.ArrayNode args = (com.fasterxml.jackson.databind.node.ArrayNode) item.get("args");
            for (com.fasterxml.jackson.databind.JsonNode i : ((com.fasterxml.jackson.databind.node.ObjectNode) item)
                    .remove("folderArgs")) {
                args.set(i.asInt(), abs.resolve(args.get(i.asInt()).asText()).normalize().toString());
            }
        }
        Files.writeString(planFile, plan.toString());
        Files.delete(out.resolve("batch/status/run-0000.json"));
        CliRun resumed = CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume");
        assertEquals(0, resumed.exit(), resumed.out() + resumed.err());
        assertTrue(resumed.out().contains("run-0000: done"), resumed.out());
    }

    private static List<String> names(Path folder) throws Exception {
        try (java.util.stream.Stream<Path> s = Files.list(folder)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void aSweepKilledMidwayLeavesEachRunFolderCompleteOrAbsentAndResumeRedoesOnlyTheUnfinished() throws Exception {
        Path spec = spec("{\"seconds\": 10, \"parameters\": {\"cpg.intervalMs\": [120, 135, 150]}}");
        Path out = dir.resolve("k");
        Process child = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), Main.class.getName(), "sweep",
                spec.toString(), "--out", out.toString(), "--threads", "1")
                .redirectErrorStream(true).redirectOutput(dir.resolve("child.log").toFile()).start();
        long until = System.nanoTime() + 120_000_000_000L;
        java.util.function.BooleanSupplier simulating = () -> {
            try (java.util.stream.Stream<Path> s = Files.list(out.resolve("runs"))) {
                return s.anyMatch(p -> p.getFileName().toString().startsWith("..run-0001.part.partial-"));
            } catch (java.io.IOException e) {
                return false;
            }
        };
        while (!simulating.getAsBoolean() && child.isAlive() && System.nanoTime() < until) {
            Thread.sleep(1);
        }
        child.destroyForcibly().waitFor();
        assertTrue(Files.isDirectory(out.resolve("runs/run-0000")), Files.readString(dir.resolve("child.log")));
        List<String> before = names(out.resolve("runs")).stream().filter(n -> !n.startsWith(".")).toList();
        assertTrue(before.size() < 3, "killed before the sweep ended: " + before);
        List<String> doneBefore = new java.util.ArrayList<>();
        for (String id : List.of("run-0000", "run-0001", "run-0002")) {
            if (Files.isRegularFile(out.resolve("batch/status/" + id + ".json"))) {
                doneBefore.add(id);
            }
        }
        assertEquals(List.of("run-0000"), doneBefore, "killed while run-0001 was being simulated into its hidden folder");
        CliRun jobs = CliRun.of("jobs", out.toString());
        assertTrue(jobs.out().matches("(?s).*run-0001  killed .*"), jobs.out());

        CliRun resumed = CliRun.of("sweep", spec.toString(), "--out", out.toString(), "--resume", "--threads", "1");

        assertEquals(0, resumed.exit(), resumed.out() + resumed.err());
        assertTrue(resumed.out().contains("3 of 3 runs done, 0 failed (1 up to date"), resumed.out());
        for (String id : doneBefore) {
            assertFalse(resumed.out().contains(id + ": done"), id + " was done before the kill: " + resumed.out());
        }
        assertEquals(List.of("run-0000", "run-0001", "run-0002"), names(out.resolve("runs")),
                "no hidden leftovers of the killed run");
        List<String> complete = names(out.resolve("runs/run-0002"));
        for (String id : before) {
            assertEquals(complete, names(out.resolve("runs/" + id)), id + " existed after the kill, so it is complete");
        }
        assertFalse(Files.exists(dir.resolve(".k.lock")), "the killed sweep's lock was stale and taken over");
        assertEquals(0, CliRun.of("jobs", out.toString(), "--collect").exit());
    }

    @Test
    void aBadSpecIsOneLineNamingTheFieldAndExitTwo() throws Exception {
        String[][] cases = {
            {"{\"seconds\": 1, \"design\": \"grid\", \"parameters\": {\"cpg.intervalMs\": [120, \"x\"]}}", "parameters.cpg.intervalMs"},
            {"{\"seconds\": 1, \"design\": \"lhs\", \"parameters\": {\"cpg.intervalMs\": {\"lo\": 1, \"hi\": 2}}}", "samples"},
            {"{\"seconds\": 1, \"design\": \"lhs\", \"samples\": 2, \"parameters\": {\"cpg.intervalMs\": {\"lo\": 3, \"hi\": 2}}}",
                "parameters.cpg.intervalMs"},
            {"{\"seconds\": -1, \"parameters\": {\"cpg.intervalMs\": [1]}}", "seconds"},
            {"{\"seconds\": 1, \"design\": \"sobol\", \"parameters\": {\"cpg.intervalMs\": [1]}}", "design"},
            {"{\"seconds\": 1, \"parameters\": {\"cpg.noSuchKey\": [1]}}", "parameters.cpg.noSuchKey"},
            {"{\"seconds\": 1, \"parameters\": {\"cpg.intervalMs\": [-5]}}", "cpg.intervalMs"},
            {"{\"seconds\": 1, \"paramters\": {}}", "paramters"},
        };
        for (String[] c : cases) {
            Path out = dir.resolve("bad");
            CliRun r = CliRun.of("sweep", spec(c[0]).toString(), "--out", out.toString());
            assertEquals(2, r.exit(), c[0] + ": " + r.out() + r.err());
            assertEquals(1, r.errLines(), r.err());
            assertTrue(r.err().contains(c[1]), c[1] + " named in: " + r.err());
            assertFalse(Files.exists(out.resolve("batch")), "nothing planned for " + c[0]);
        }
    }
}
