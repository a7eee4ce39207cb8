package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.Faults;

/**
 * The hostile-input campaign's faults that need a process of their own: a run killed with SIGKILL,
 * a fit stopped with SIGINT, two writers of one folder. The child JVMs run the real {@code Main}.
 */
class HostileProcessTest {
    @TempDir
    Path dir;

    /** A simulate slow enough to be caught mid-run: the 3D engine, about 5 times real time. */
    private static String[] slowRun(Path out, String... extra) {
        return Stream.concat(Stream.of("simulate", "--out", out.toString(), "--engine", "ode", "--seconds", "120", "--quiet"),
                Stream.of(extra)).toArray(String[]::new);
    }

    private static Path lockOf(Path out) {
        return out.resolveSibling("." + out.getFileName() + ".lock");
    }

    private static List<String> hidden(Path folder, Path out) throws Exception {
        try (Stream<Path> s = Files.list(folder)) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.startsWith("." + out.getFileName())).toList();
        }
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out waiting for " + what);
            }
            Thread.sleep(100);
        }
    }

    @Test
    void aRunKilledMidwayLeavesNoFolderAndTheNextRunTakesOverItsLock() throws Exception {
        Path out = dir.resolve("run");
        try (Faults faults = new Faults()) {
            Process p = faults.wormsim(dir.resolve("child.log"), slowRun(out));
            await(() -> Files.exists(lockOf(out)), "the child's lock");
            Thread.sleep(1500);
            Faults.signal(p, "KILL");
            p.waitFor(30, TimeUnit.SECONDS);
        }
        assertFalse(Files.exists(out), "a killed run leaves no folder that could be taken for a result");
        assertFalse(hidden(dir, out).isEmpty(), "it left its lock and its staging folder");
        CliRun next = CliRun.of("simulate", "--out", out.toString(), "--seconds", "2", "--quiet");
        assertEquals(0, next.exit(), next.err());
        assertEquals(List.of(), hidden(dir, out), "the next writer removed the dead one's lock and staging folder");
        assertTrue(Files.readString(out.resolve("run.json")).contains("\"complete\" : true"));
    }

    @Test
    void aForcedRunKilledMidwayKeepsTheOldCompleteFolderWhole() throws Exception {
        Path out = dir.resolve("run");
        assertEquals(0, CliRun.of("simulate", "--out", out.toString(), "--seconds", "2", "--seed", "1", "--quiet").exit());
        Files.writeString(out.resolve("worm.wcon.zip"), "a stale file of an older run");
        String before = Files.readString(out.resolve("worm.skeleton.csv"));
        try (Faults faults = new Faults()) {
            Process p = faults.wormsim(dir.resolve("child.log"), slowRun(out, "--force", "--seed", "2"));
            await(() -> Files.exists(lockOf(out)), "the child's lock");
            Thread.sleep(1500);
            Faults.signal(p, "KILL");
            p.waitFor(30, TimeUnit.SECONDS);
        }
        assertEquals(before, Files.readString(out.resolve("worm.skeleton.csv")), "the old run is untouched");
        assertTrue(Files.readString(out.resolve("run.json")).contains("\"seed\" : 1"));
        CliRun forced = CliRun.of("simulate", "--out", out.toString(), "--seconds", "2", "--seed", "3", "--force", "--quiet");
        assertEquals(0, forced.exit(), forced.err());
        assertFalse(Files.exists(out.resolve("worm.wcon.zip")), "--force replaces the folder whole: no stale file stays");
        assertTrue(Files.readString(out.resolve("run.json")).contains("\"seed\" : 3"));
    }

    @Test
    void aSecondWriterOfOneFolderIsRefusedWithTheHolderNamed() throws Exception {
        Path out = dir.resolve("run");
        try (Faults faults = new Faults()) {
            Process p = faults.wormsim(dir.resolve("child.log"), slowRun(out));
            await(() -> Files.exists(lockOf(out)), "the child's lock");
            CliRun second = CliRun.of("simulate", "--out", out.toString(), "--seconds", "2", "--quiet");
            assertEquals(2, second.exit(), second.err());
            assertEquals(1, second.errLines(), second.err());
            assertTrue(second.err().contains("being written by process " + p.pid()), second.err());
            CliRun forced = CliRun.of("simulate", "--out", out.toString(), "--seconds", "2", "--quiet", "--force");
            assertEquals(2, forced.exit(), "--force does not break another writer's lock: " + forced.err());
            Faults.signal(p, "KILL");
            p.waitFor(30, TimeUnit.SECONDS);
        }
    }

    @Test
    void aFitStoppedWithCtrlCWritesItsStateAndExitsOneAndNoSecondFitWritesBesideIt() throws Exception {
        Path out = dir.resolve("fit");
        Path log = dir.resolve("fit.log");
        try (Faults faults = new Faults()) {
            Process p = faults.wormsim(log, "fit", "--target", "data/targets/n2-forward-speed.json", "--out",
                    out.toString(), "--no-default-free", "--free", "cpg.intervalMs=80:200", "--seconds", "6", "--warmup", "2",
                    "--evaluations", "400", "--threads", "1");
            await(() -> lines(out.resolve("evaluations.csv")) > 3, "a few evaluations");
            CliRun second = CliRun.of("fit", "--target", "data/targets/n2-forward-speed.json", "--out", out.toString(),
                    "--no-default-free", "--free", "cpg.intervalMs=80:200", "--seconds", "6", "--warmup", "2", "--resume");
            assertEquals(2, second.exit(), second.err());
            assertTrue(second.err().contains("being written by process " + p.pid()), second.err());
            Faults.signal(p, "INT");
            assertTrue(p.waitFor(120, TimeUnit.SECONDS), "the fit stops after the generation under way");
            assertEquals(1, p.exitValue(), Files.readString(log));
        }
        assertTrue(Files.readString(out.resolve("fit.json")).contains("\"stoppedEarly\" : true"));
    }

    @Test
    void aRunTooLargeForTheHeapIsOneLineAndLeavesNothing() throws Exception {
        Path out = dir.resolve("run");
        Path log = dir.resolve("oom.log");
        try (Faults faults = new Faults()) {
            Process p = faults.wormsim(List.of("-Xmx48m"), log, "simulate", "--out", out.toString(), "--seconds", "86400",
                    "--fps", "400", "--quiet");
            assertTrue(p.waitFor(120, TimeUnit.SECONDS), "a day's frames at 400/s outgrow 48 MB within seconds");
            assertEquals(2, p.exitValue(), Files.readString(log));
        }
        List<String> lines = Files.readAllLines(log).stream().filter(l -> !l.isBlank()).toList();
        assertEquals(1, lines.size(), String.join("\n", lines));
        assertTrue(lines.get(0).startsWith("wormsim: out of memory: ") && lines.get(0).contains("-Xmx"), lines.get(0));
        assertFalse(Files.exists(out));
        assertEquals(List.of(), hidden(dir, out), "no staging folder or lock is left");
    }

    private static long lines(Path p) {
        try (Stream<String> s = Files.lines(p)) {
            return s.count();
        } catch (Exception e) {
            return 0;
        }
    }
}
