package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.base.Json;
import org.wormsim.replay.ReplayRun;

/**
 * {@code simulate --replay}: a measured worm's bends driven through the physics. A worm the model
 * itself simulated is the one real path whose physics is known exactly: replayed on the same
 * medium it must retrace its path, up to the resampling of its skeleton into 25 equal segments and
 * back onto the model's joints (docs/MODEL.md, "Replay": within 0.02 L).
 */
class SimulateReplayTest {
    @TempDir
    Path dir;

    private Path simulated(String engine, double seconds) {
        Path run = dir.resolve("sim-" + engine);
        CliRun r = CliRun.of("simulate", "--seconds", String.valueOf(seconds), "--engine", engine, "--quiet", "--out",
                run.toString());
        assertEquals(0, r.exit(), r.err());
        return run.resolve("worm.skeleton.csv");
    }

    private static double pathErrorMean(Path out) throws Exception {
        JsonNode run = Json.mapper().readTree(out.resolve("run.json").toFile());
        return run.path("options").path("pathErrorMeanBodyLengths").asDouble(Double.NaN);
    }

    @ParameterizedTest
    @CsvSource({"planar, 20", "ode, 6"})
    void aSimulatedWormReplayedOnItsOwnAgarRetracesItsPath(String engine, double seconds) throws Exception {
        Path skeleton = simulated(engine, seconds);
        Path out = dir.resolve("replay-" + engine);
        CliRun r = CliRun.of("simulate", "--replay", skeleton.toString(), "--engine", engine, "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("path error vs real"), r.out());
        double err = pathErrorMean(out);
        System.out.printf("%s: replay of a %.0f s simulated run retraces it within %.4f L on average%n", engine, seconds, err);
        assertTrue(err < 0.02, engine + ": mean path error " + err + " L");
        for (String f : List.of("config.json", "run.json", "worm.skeleton.csv", "worm.wcon", ReplayRun.PATH_CSV,
                ReplayRun.PATH_PNG)) {
            assertTrue(Files.size(out.resolve(f)) > 0, f);
        }
        JsonNode run = Json.mapper().readTree(out.resolve("run.json").toFile());
        assertEquals(skeleton.toString(), run.path("options").path("replay").asText());
        assertFalse(run.path("version").asText().isEmpty());
    }

    @Test
    void theWconOfARunReplaysAsItsSkeletonFile() throws Exception {
        Path skeleton = simulated("planar", 4);
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        assertEquals(0, CliRun.of("simulate", "--replay", skeleton.toString(), "--quiet", "--out", a.toString()).exit());
        assertEquals(0, CliRun.of("simulate", "--replay", skeleton.resolveSibling("worm.wcon").toString(), "--quiet",
                "--out", b.toString()).exit());
        assertEquals(pathErrorMean(a), pathErrorMean(b), 1e-3);
    }

    @Test
    void aReplayIsTheSameEveryTime() throws Exception {
        Path skeleton = simulated("planar", 4);
        List<byte[]> outs = new ArrayList<>();
        for (String name : List.of("one", "two")) {
            Path out = dir.resolve(name);
            assertEquals(0, CliRun.of("simulate", "--replay", skeleton.toString(), "--quiet", "--out", out.toString()).exit());
            outs.add(Files.readAllBytes(out.resolve("worm.skeleton.csv")));
            outs.add(Files.readAllBytes(out.resolve(ReplayRun.PATH_CSV)));
        }
        assertArrayEquals(outs.get(0), outs.get(2));
        assertArrayEquals(outs.get(1), outs.get(3));
    }

    @Test
    void framesWithoutALineAreInterpolatedAndTheOutputSaysSo() throws Exception {
        Path skeleton = simulated("planar", 4);
        Path gappy = withoutLines(skeleton, 40, 45, "gappy.skeleton.csv");
        Path out = dir.resolve("out");
        CliRun r = CliRun.of("simulate", "--replay", gappy.toString(), "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("5 without a line interpolated"), r.out());
        JsonNode run = Json.mapper().readTree(out.resolve("run.json").toFile());
        assertEquals(5, run.path("options").path("replayInterpolatedFrames").asInt());
        assertTrue(pathErrorMean(out) < 0.02);
    }

    /** {@code skeleton} with frames {@code from} (inclusive) to {@code to} (exclusive) turned into no_worm rows, as {@code name}. */
    private Path withoutLines(Path skeleton, int from, int to, String name) throws Exception {
        List<String> lines = new ArrayList<>(Files.readAllLines(skeleton));
        int header = lines.indexOf(lines.stream().filter(l -> l.startsWith("frame,")).findFirst().orElseThrow());
        for (int f = from; f < to && header + 1 + f < lines.size(); f++) {
            String[] c = lines.get(header + 1 + f).split(",", -1);
            lines.set(header + 1 + f, c[0] + "," + c[1] + ",no_worm" + ",".repeat(c.length - 3));
        }
        Path out = dir.resolve(name);
        Files.write(out, lines);
        return out;
    }

    private void assertRefused(Path out, String expected, String... args) {
        CliRun r = CliRun.of(args);
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains(expected), r.err());
        assertFalse(r.err().contains("Exception"), r.err());
        assertFalse(Files.exists(out), "no output folder after a refusal");
    }

    private Path kymogram(String... rows) throws Exception {
        Path k = dir.resolve("k.csv");
        Files.writeString(k, "frame,joint01,joint02,joint03\n" + String.join("\n", rows) + "\n");
        return k;
    }

    private void assertKymogramRefused(String expected, String... rows) throws Exception {
        Path out = dir.resolve("out");
        assertRefused(out, expected, "simulate", "--replay", kymogram(rows).toString(), "--replay-fps", "10", "--out",
                out.toString());
    }

    @Test
    void aKymogramWithoutAFrameRateIsRefused() throws Exception {
        Path out = dir.resolve("out");
        Path k = kymogram("0,0.1,0.2,0.1", "1,0.2,0.1,0.0");
        assertRefused(out, "--replay-fps", "simulate", "--replay", k.toString(), "--out", out.toString());
    }

    @Test
    void aKymogramWithANanAngleNamesItsLineAndColumn() throws Exception {
        assertKymogramRefused("line 3, column 3", "0,0.1,0.2,0.1", "1,0.2,NaN,0.0");
    }

    @Test
    void aKymogramRowWithTooFewJointsNamesItsLine() throws Exception {
        assertKymogramRefused("line 3", "0,0.1,0.2,0.1", "1,0.2,0.1");
    }

    @Test
    void aKymogramWithAMissingFrameNamesIt() throws Exception {
        assertKymogramRefused("frame 2 after frame 0", "0,0.1,0.2,0.1", "2,0.2,0.1,0.0");
    }

    @Test
    void aSkeletonFileWithOneLineIsRefused() throws Exception {
        Path skeleton = simulated("planar", 1);
        Path one = withoutLines(skeleton, 1, Integer.MAX_VALUE, "one.skeleton.csv");
        Path out = dir.resolve("out");
        assertRefused(out, "centre lines on at least 2 frames", "simulate", "--replay", one.toString(), "--out", out.toString());
    }

    @Test
    void aFrameRateBeyondOnePerPhysicsStepIsRefused() throws Exception {
        Path out = dir.resolve("out");
        Path k = kymogram("0,0.1,0.2,0.1", "1,0.2,0.1,0.0");
        assertRefused(out, "one frame per physics step", "simulate", "--replay", k.toString(), "--replay-fps", "1000",
                "--out", out.toString());
    }

    /** Two straight worms crawling along x, ids "a" and "b", 3 frames at 1 s. */
    private Path twoWorms() throws Exception {
        StringBuilder b = new StringBuilder("{\"units\": {\"t\": \"s\", \"x\": \"um\", \"y\": \"um\"}, \"data\": [");
        for (String id : List.of("a", "b")) {
            b.append(id.equals("a") ? "" : ",").append("{\"id\": \"").append(id).append("\", \"t\": [0, 1, 2], \"x\": [");
            for (int f = 0; f < 3; f++) {
                b.append(f == 0 ? "" : ",").append("[");
                for (int p = 0; p < 26; p++) {
                    b.append(p == 0 ? "" : ",").append(1000 - 40 * p + 10 * f);
                }
                b.append("]");
            }
            b.append("], \"y\": [");
            for (int f = 0; f < 3; f++) {
                b.append(f == 0 ? "" : ",").append("[").append(String.join(",", java.util.Collections.nCopies(26,
                        id.equals("a") ? "0" : "500"))).append("]");
            }
            b.append("]}");
        }
        Path w = dir.resolve("two.wcon");
        Files.writeString(w, b.append("]}"));
        return w;
    }

    @Test
    void aWconOfSeveralWormsNeedsTheIdOfOne() throws Exception {
        Path w = twoWorms();
        Path out = dir.resolve("out");
        assertRefused(out, "pick one with --replay-id", "simulate", "--replay", w.toString(), "--out", out.toString());
        assertRefused(out, "holds no worm of that id (ids a, b)", "simulate", "--replay", w.toString(), "--replay-id", "c",
                "--out", out.toString());
        CliRun r = CliRun.of("simulate", "--replay", w.toString(), "--replay-id", "b", "--quiet", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
    }

    @Test
    void aReplayTakesItsDurationAndFrameRateFromItsFile() throws Exception {
        Path out = dir.resolve("out");
        Path k = kymogram("0,0.1,0.2,0.1", "1,0.2,0.1,0.0");
        assertRefused(out, "--seconds: a --replay runs as long", "simulate", "--replay", k.toString(), "--replay-fps", "10",
                "--seconds", "5", "--out", out.toString());
        assertRefused(out, "--seed", "simulate", "--replay", k.toString(), "--replay-fps", "10", "--seed", "3",
                "--out", out.toString());
    }
}
