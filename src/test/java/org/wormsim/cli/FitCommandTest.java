package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.fit.FitRun;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/** {@code wormsim fit} through the real command line: outputs, determinism, resume and bad input. */
class FitCommandTest {
    @TempDir
    Path dir;

    /** A literature target: frequency and amplitude of a faster, wider worm than the paper's. */
    private Path literature() throws Exception {
        Path f = dir.resolve("lit.json");
        if (!Files.exists(f)) {
            Files.writeString(f, "{\"name\": \"lit\", \"source\": \"test values\", \"features\": {"
                    + "\"frequency_hz\": {\"mean\": 0.4, \"sd\": 0.02}, \"amplitude_pct\": {\"mean\": 13, \"sd\": 1}}}");
        }
        return f;
    }

    /** A small fit: two free parameters, short runs, a fixed budget. */
    private List<String> small(Path out, String... extra) throws Exception {
        List<String> a = new ArrayList<>(List.of("fit", "--target", literature().toString(), "--out", out.toString(),
                "--no-default-free", "--free", "cpg.intervalMs=80:200", "--free", "environment.friction.lateral=1:20:log",
                "--seconds", "8", "--warmup", "2", "--evaluations", "40", "--seed", "5"));
        a.addAll(List.of(extra));
        return a;
    }

    private static CliRun run(List<String> args) {
        return CliRun.of(args.toArray(String[]::new));
    }

    @Test
    void writesFittedConfigLogReportAndSettings() throws Exception {
        Path out = dir.resolve("fit");
        CliRun r = run(small(out));
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("uses frequency, amplitude"), r.out());
        for (String f : new String[] {"fitted.json", "evaluations.csv", "fit.json", "report/index.html",
            "report/convergence.png"}) {
            assertTrue(Files.isRegularFile(out.resolve(f)), f);
        }
        List<String> log = Files.readAllLines(out.resolve(FitRun.EVALUATIONS));
        assertTrue(log.size() > 10 && log.get(0).startsWith("eval,u_cpg.intervalMs,"), log.get(0));
        WormConfig fitted = ModelConfigs.loader().load(out.resolve("fitted.json"), List.of());
        assertTrue(fitted.cpg().intervalMs() >= 80 && fitted.cpg().intervalMs() <= 200);
        String fj = Files.readString(out.resolve("fit.json"));
        assertTrue(fj.contains("\"version\"") && fj.contains("\"evaluationsPerMinute\""), fj);
    }

    /** The result depends on the seed and the budget, not on how many threads evaluate. */
    @Test
    void sameSeedGivesByteIdenticalResultsOnOneAndTwoThreads() throws Exception {
        Path one = dir.resolve("one");
        Path two = dir.resolve("two");
        assertEquals(0, run(small(one, "--threads", "1")).exit());
        assertEquals(0, run(small(two, "--threads", "2")).exit());
        assertArrayEquals(Files.readAllBytes(one.resolve("fitted.json")), Files.readAllBytes(two.resolve("fitted.json")));
        assertArrayEquals(Files.readAllBytes(one.resolve("evaluations.csv")), Files.readAllBytes(two.resolve("evaluations.csv")));
    }

    /**
     * A fit killed midway leaves its log (with a torn last line) and a best-so-far; resuming ends
     * where the uninterrupted fit ends.
     */
    @Test
    void resumeAfterAnInterruptionEndsAtTheUninterruptedResult() throws Exception {
        Path whole = dir.resolve("whole");
        assertEquals(0, run(small(whole)).exit());
        Path cut = dir.resolve("cut");
        assertEquals(0, run(small(cut)).exit());
        List<String> lines = Files.readAllLines(cut.resolve(FitRun.EVALUATIONS));
        String kept = String.join("\n", lines.subList(0, 12)) + "\n" + lines.get(12).substring(0, 20);
        Files.writeString(cut.resolve(FitRun.EVALUATIONS), kept, StandardCharsets.UTF_8);
        Files.delete(cut.resolve("fitted.json"));
        List<String> other = small(cut, "--resume");
        other.set(other.indexOf("--seconds") + 1, "9");
        CliRun changed = run(other);
        assertEquals(2, changed.exit(), "a resume with other settings would reuse values of another fit");
        assertTrue(changed.err().contains("--resume: settings differ"), changed.err());
        CliRun r = run(small(cut, "--resume"));
        assertEquals(0, r.exit(), r.err());
        assertArrayEquals(Files.readAllBytes(whole.resolve("fitted.json")), Files.readAllBytes(cut.resolve("fitted.json")));
        assertArrayEquals(Files.readAllBytes(whole.resolve("evaluations.csv")), Files.readAllBytes(cut.resolve("evaluations.csv")));
    }

    private void assertUsageError(CliRun r, String expected) {
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains(expected), r.err());
        assertEquals(1, r.errLines(), "one line: " + r.err());
        assertFalse(r.err().contains("Exception") || r.err().contains("\tat "), r.err());
    }

    @Test
    void badInputsAreOneLineErrorsWithExitCodeTwo() throws Exception {
        Path out = dir.resolve("bad");
        String lit = literature().toString();
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--free", "cpg.nosuch=1:2"),
                "--free cpg.nosuch: unknown model key");
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--free", "cpg.intervalMs=200:80"),
                "need lo < hi");
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--free", "cpg.intervalMs=-50:100"),
                "the model does not accept -50");
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--free", "cpg.weights@j5=0:1"),
                "no knot at joint 5");
        Path garbage = dir.resolve("garbage.skeleton.csv");
        Files.writeString(garbage, "hello\n");
        assertUsageError(CliRun.of("fit", "--target", garbage.toString(), "--out", out.toString()), "garbage.skeleton.csv");
        assertUsageError(CliRun.of("fit", "--target", dir.resolve("missing.json").toString(), "--out", out.toString()),
                "no such file");
        Path sim = dir.resolve("sim");
        assertEquals(0, CliRun.of("simulate", "--seconds", "2", "--out", sim.toString(), "--quiet").exit());
        assertUsageError(CliRun.of("fit", "--target", sim.resolve("worm.skeleton.csv").toString(), "--frames", "900:950",
                "--out", out.toString()), "no usable frames");
        Path badLit = dir.resolve("badlit.json");
        Files.writeString(badLit, "{\"features\": {\"frequency_hz\": {\"mean\": 0.3}}}");
        assertUsageError(CliRun.of("fit", "--target", badLit.toString(), "--out", out.toString()), "\"sd\" > 0");
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--weight", "tail=2"), "--weight tail=2");
        assertUsageError(CliRun.of("fit", "--target", lit, "--out", out.toString(), "--joint-group", "0"),
                "--joint-group 0: must be a whole number >= 1");
        Path plate = org.wormsim.wcon.WconTestFiles.write(dir.resolve("plate.wcon"), org.wormsim.wcon.WconTestFiles.threeWorms(41));
        assertUsageError(CliRun.of("fit", "--target", plate.toString(), "--id", "9", "--out", out.toString()),
                "no worm with id 9 (ids in the file: 1, 2, 3)");
        assertFalse(Files.exists(out.resolve("fitted.json")));
    }
}
