package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.io.ModelConfigs;

/**
 * {@code wormsim experiment gait-adaptation} (docs/VALIDATION.md, "Gait adaptation"), run as a user
 * runs it but with shorter runs: both controllers in fluids from 1 to 10⁵ mPa·s and on agar films.
 */
class GaitAdaptationCommandTest {
    private static final double[] VISCOSITIES = {1, 3, 10, 30, 100, 300, 1000, 3000, 10000, 30000, 100000};
    /** The extractor measures a sinusoid's frequency within 1 % (docs/FEATURES.md). */
    private static final double EXTRACTOR = 0.01;

    @TempDir
    Path dir;

    @Test
    void writesThePlotAndTheTableAndTheControllersDifferAsTheirDesignsPredict() throws Exception {
        Path out = dir.resolve("ga");
        CliRun r = CliRun.of("experiment", "gait-adaptation", "--seconds", "13", "--warmup", "3", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(Files.size(out.resolve("gait_adaptation.png")) > 10_000, "plot written");
        List<String> rows = Files.readAllLines(out.resolve("results.csv"));
        assertEquals(1 + 2 * (VISCOSITIES.length + 4), rows.size(), "one row per controller and medium");
        assertTrue(rows.stream().skip(1).allMatch(l -> l.endsWith(",")), "no run failed");
        JsonNode run = Json.mapper().readTree(out.resolve("run.json").toFile());
        assertTrue(run.hasNonNull("version"));
        JsonNode f = Json.mapper().readTree(out.resolve("findings.json").toFile());

        double clock = 1 / ModelConfigs.defaults().cpg().periodS();
        f.fieldNames().forEachRemaining(k -> {
            if (k.startsWith("cpg_") && k.endsWith("_frequency_hz")) {
                assertEquals(clock, f.get(k).asDouble(), EXTRACTOR * clock, k);
            }
        });
        double previous = Double.POSITIVE_INFINITY;
        for (double eta : VISCOSITIES) {
            double hz = f.get("proprioceptive_eta_" + (long) eta + "_frequency_hz").asDouble();
            assertTrue(hz <= previous * (1 + EXTRACTOR), "proprioceptive frequency does not rise at " + eta + " mPa·s");
            previous = hz;
        }
        // A bend driven at full activation against drag alone takes a time proportional to the drag
        // to reach its threshold: at high load the period grows as the viscosity, slope -1 in log-log.
        double slope = f.get("proprioceptive_frequency_log_slope_1000_to_100000").asDouble();
        assertEquals(-1, slope, 0.1, "high-load slope of log frequency against log viscosity");
    }
}
