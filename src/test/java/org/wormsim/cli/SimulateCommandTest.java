package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SimulateCommandTest {
    @TempDir
    Path dir;

    private void assertUsageError(CliRun r, String expected) {
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains(expected), r.err());
        assertFalse(r.err().contains("Exception"), "no stack trace: " + r.err());
        assertFalse(r.err().contains("\tat "), "no stack trace: " + r.err());
    }

    private boolean empty(Path d) throws Exception {
        if (!Files.exists(d)) {
            return true;
        }
        try (Stream<Path> s = Files.list(d)) {
            return s.findAny().isEmpty();
        }
    }

    @Test
    void negativeDurationIsAUsageError() throws Exception {
        Path out = dir.resolve("run");
        assertUsageError(CliRun.of("simulate", "--seconds", "-1", "--out", out.toString()), "--seconds");
        assertTrue(empty(out));
    }

    @Test
    void absurdDurationIsAUsageError() {
        assertUsageError(CliRun.of("simulate", "--seconds", "1e9", "--out", dir.resolve("r").toString()), "--seconds");
    }

    @Test
    void nonNumericDurationIsAUsageError() {
        assertUsageError(CliRun.of("simulate", "--seconds", "abc", "--out", dir.resolve("r").toString()), "--seconds");
    }

    @Test
    void badConfigValueNamesTheField() throws Exception {
        Path out = dir.resolve("run");
        CliRun r = CliRun.of("simulate", "--seconds", "1", "--set", "environment.friction.lateral=-3", "--out", out.toString());
        assertUsageError(r, "environment.friction.lateral");
        assertEquals(1, r.errLines(), r.err());
        assertTrue(empty(out));
    }

    @Test
    void unknownConfigKeyInFileNamesTheKey() throws Exception {
        Path cfg = dir.resolve("my.json");
        Files.writeString(cfg, "{\"cpg\": {\"wavelength\": 20}}");
        assertUsageError(CliRun.of("simulate", "--config", cfg.toString(), "--out", dir.resolve("r").toString()),
                "cpg.wavelength");
    }

    @Test
    void missingConfigFileIsNamed() {
        assertUsageError(CliRun.of("simulate", "--config", dir.resolve("nope.json").toString(),
                "--out", dir.resolve("r").toString()), "nope.json");
    }

    @Test
    void nonEmptyOutWithoutForceIsRefused() throws Exception {
        Path out = Files.createDirectories(dir.resolve("run"));
        Files.writeString(out.resolve("keep.txt"), "mine");
        assertUsageError(CliRun.of("simulate", "--seconds", "0.1", "--out", out.toString()), "--force");
        assertEquals("mine", Files.readString(out.resolve("keep.txt")));
    }

    @Test
    void unwritableOutIsAUsageError() throws Exception {
        Path file = Files.writeString(dir.resolve("plain-file"), "x");
        assertUsageError(CliRun.of("simulate", "--seconds", "0.1", "--out", file.resolve("sub").toString()), "--out");
    }

    @Test
    void outThatIsAFileIsAUsageError() throws Exception {
        Path file = Files.writeString(dir.resolve("plain-file"), "x");
        assertUsageError(CliRun.of("simulate", "--seconds", "0.1", "--out", file.toString()), "not a folder");
    }

    @Test
    void shortRunWritesConfigVersionSkeletonAndWcon() throws Exception {
        Path out = dir.resolve("run");
        CliRun r = CliRun.of("simulate", "--seconds", "0.4", "--fps", "10", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(Files.readString(out.resolve("run.json")).contains("\"version\""));
        assertTrue(Files.readString(out.resolve("config.json")).contains("\"wavelengthJoints\" : 22"));
        long rows = Files.readAllLines(out.resolve("worm.skeleton.csv")).stream()
                .filter(l -> !l.startsWith("#") && !l.startsWith("frame")).count();
        assertEquals(5, rows);
        assertTrue(Files.readString(out.resolve("worm.wcon")).contains("\"head\" : \"L\""));
        assertTrue(r.out().contains("µm/s"), r.out());
    }

    @Test
    void sameConfigGivesByteIdenticalOutputs() throws Exception {
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        assertEquals(0, CliRun.of("simulate", "--seconds", "3", "--seed", "7", "--out", a.toString()).exit());
        assertEquals(0, CliRun.of("simulate", "--seconds", "3", "--seed", "7", "--out", b.toString()).exit());
        for (String f : new String[] {"worm.skeleton.csv", "worm.wcon", "config.json", "run.json", "worm.frames.csv"}) {
            assertEquals(-1L, Files.mismatch(a.resolve(f), b.resolve(f)), f);
        }
    }

    @Test
    void differentSeedsStartTheGaitAtDifferentPhases() throws Exception {
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        assertEquals(0, CliRun.of("simulate", "--seconds", "2", "--seed", "1", "--out", a.toString()).exit());
        assertEquals(0, CliRun.of("simulate", "--seconds", "2", "--seed", "2", "--out", b.toString()).exit());
        // the frames, not the header (which names the seed): the worm itself must move differently
        var fa = org.wormsim.io.SkeletonFile.read(a.resolve("worm.skeleton.csv")).frames();
        var fb = org.wormsim.io.SkeletonFile.read(b.resolve("worm.skeleton.csv")).frames();
        assertEquals(fa.get(0).spine(), fb.get(0).spine(), "both start straight at rest");
        assertFalse(fa.get(fa.size() - 1).spine().equals(fb.get(fb.size() - 1).spine()), "the gaits differ by 2 s");
    }

    /**
     * Muscles 4000 times stronger than the model's (fMax 2.5 pN·m → 10 nN·m) fling the head
     * faster than any worm moves, and the state bounds stop the run: a real failure, reported with
     * its time and place, the frames before it kept.
     */
    @Test
    void numericalFailureStopsWithTimeAndPlaceAndKeepsEarlierFrames() throws Exception {
        Path out = dir.resolve("run");
        CliRun r = CliRun.of("simulate", "--seconds", "4", "--fps", "10", "--set", "muscles.cuticleStiffnessNmPerRad=1e-8",
                "--out", out.toString());
        assertEquals(1, r.exit(), r.err());
        assertTrue(r.err().matches("(?s).*simulation failed at t = [0-9.]+ s: segment S[0-9]+ moves at .*"), r.err());
        assertFalse(r.err().contains("\tat "), r.err());
        String run = Files.readString(out.resolve("run.json"));
        assertTrue(run.contains("\"complete\" : false"), run);
        String skeleton = Files.readString(out.resolve("worm.skeleton.csv"));
        assertTrue(skeleton.contains("# failure: simulation failed at t = "), "the file says it is incomplete");
        long rows = skeleton.lines().filter(l -> l.matches("^[0-9]+,.*")).count();
        assertTrue(rows >= 1 && rows < 41, rows + " frames kept");
    }

    /** {@code --engine ode} runs the ode4j engine at its own numerics, and the run's folder says so. */
    @Test
    void engineOdeRunsTheThreeDimensionalEngineAtItsStepAndRecordsIt() throws Exception {
        Path out = dir.resolve("ode");
        CliRun r = CliRun.of("simulate", "--engine", "ode", "--seconds", "0.5", "--quiet", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        var config = org.wormsim.base.Json.mapper().readTree(out.resolve("config.json").toFile());
        assertEquals("ODE_3D", config.at("/numerics/engine").asText());
        double shippedStepMs;
        try (var in = getClass().getResourceAsStream(org.wormsim.io.ModelConfigs.ENGINES + "ode.json")) {
            shippedStepMs = org.wormsim.base.Json.mapper().readTree(in).at("/numerics/stepMs").asDouble();
        }
        assertEquals(shippedStepMs, config.at("/numerics/stepMs").asDouble(), 0);
        var run = org.wormsim.base.Json.mapper().readTree(out.resolve("run.json").toFile());
        assertEquals("ODE_3D", run.at("/options/engine").asText());
        assertTrue(run.at("/solver/physicsSteps").asLong() >= Math.round(500 / shippedStepMs) - 2, run.toString());
    }

    /** {@code --controller proprioceptive} is recorded in the run's config and drives the worm. */
    @Test
    void controllerOptionSelectsTheProprioceptiveControllerAndRecordsIt() throws Exception {
        Path prop = dir.resolve("prop");
        Path cpg = dir.resolve("cpg");
        CliRun r = CliRun.of("simulate", "--controller", "proprioceptive", "--seconds", "2", "--quiet", "--out",
                prop.toString());
        assertEquals(0, r.exit(), r.err());
        assertEquals(0, CliRun.of("simulate", "--seconds", "2", "--quiet", "--out", cpg.toString()).exit());
        var config = org.wormsim.base.Json.mapper().readTree(prop.resolve("config.json").toFile());
        assertEquals("PROPRIOCEPTIVE", config.at("/controller/kind").asText());
        String propSkeletons = Files.readString(prop.resolve("worm.skeleton.csv"));
        assertFalse(propSkeletons.equals(Files.readString(cpg.resolve("worm.skeleton.csv"))),
                "the proprioceptive worm moves differently from the CPG's");
    }

    @Test
    void unknownControllerIsAUsageError() {
        assertUsageError(CliRun.of("simulate", "--controller", "clockwork", "--out", dir.resolve("r").toString()),
                "--controller");
    }
}
