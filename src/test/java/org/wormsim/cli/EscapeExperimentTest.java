package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;

/**
 * {@code experiment escape} (docs/VALIDATION.md §9): S1's reversal and omega turn against the
 * model's, scheduled at S1's times, and S1's postures replayed along its real path. Its findings
 * are printed; the checks: S1's one turn event, the model reversing when told, a turn of the
 * model's bending deeper than its own crawl and, since the preset's turn is fitted to S1's, closing
 * within 0.5 s of S1's, and a replay on the crawling preset nearer S1's path than on the default film.
 */
class EscapeExperimentTest {
    @TempDir
    Path dir;

    @Test
    void comparesTheModelsEscapeWithS1sAndReplaysS1() throws Exception {
        Path out = dir.resolve("escape");
        CliRun r = CliRun.of("experiment", "escape", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        System.out.print(r.out());
        JsonNode f = Json.mapper().readTree(out.resolve("findings.json").toFile());
        f = f.has("findings") ? f.get("findings") : f;
        assertEquals(1, f.path("s1_turn_events").asInt(), f.toString());
        assertEquals(f.path("s1_reversal_s").asDouble(), f.path("model_reversal_s").asDouble(), 0.5, f.toString());
        assertTrue(f.path("model_turn_depth_deg").asDouble() > 1.5 * f.path("model_crawl_depth_deg").asDouble(), f.toString());
        // the preset's turn is fitted to S1's (fit --motion turn); before, it closed 2.75 s late
        double turnStart = f.path("s1_turn_s").asDouble();
        assertTrue(f.path("model_turn_events").asInt() >= 1 && Math.abs(f.path("model_turn_event_s").asDouble() - turnStart)
                <= 0.5, "the model's turn closes within 0.5 s of S1's: " + f);
        assertTrue(f.path("replay_base_mean_L").asDouble() < f.path("replay_default_film_mean_L").asDouble(), f.toString());
        for (String png : new String[] {"path.png", "bend_depth.png"}) {
            assertTrue(Files.size(out.resolve(png)) > 0, png);
        }
    }
}
