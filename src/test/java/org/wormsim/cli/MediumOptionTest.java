package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.base.Json;

/** {@code --medium agar|water|fluid:ETA} puts the worm in that medium, and says so in the run folder. */
class MediumOptionTest {
    @TempDir
    Path dir;

    @Test
    void fluidWithAViscositySwimsInItAndTheConfigRecordsIt() throws Exception {
        Path out = dir.resolve("fluid");
        CliRun r = CliRun.of("simulate", "--medium", "fluid:250", "--seconds", "0.5", "--quiet", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        var config = Json.mapper().readTree(out.resolve("config.json").toFile());
        assertEquals("FLUID", config.at("/environment/medium").asText());
        assertEquals(250, config.at("/environment/fluid/viscosityMPaS").asDouble(), 0);
    }

    @Test
    void waterIsOneMillipascalSecond() throws Exception {
        Path out = dir.resolve("water");
        assertEquals(0, CliRun.of("simulate", "--medium", "water", "--seconds", "0.5", "--quiet", "--out",
                out.toString()).exit());
        var config = Json.mapper().readTree(out.resolve("config.json").toFile());
        assertEquals("FLUID", config.at("/environment/medium").asText());
        assertEquals(1, config.at("/environment/fluid/viscosityMPaS").asDouble(), 0);
    }

    @ParameterizedTest
    @ValueSource(strings = {"mud", "fluid:", "fluid:-3", "fluid:thick"})
    void aBadMediumIsOneLineAndExitTwo(String medium) {
        CliRun r = CliRun.of("simulate", "--medium", medium, "--seconds", "0.5", "--out", dir.resolve("x").toString());
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("--medium " + medium), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertFalse(r.err().contains("\tat "), r.err());
    }
}
