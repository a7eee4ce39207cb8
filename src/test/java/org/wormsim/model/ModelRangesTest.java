package org.wormsim.model;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.wormsim.base.ConfigException;
import org.wormsim.base.Json;
import org.wormsim.io.ModelConfigs;

/** The ranges table of docs/MODEL.md §8 is what the model enforces, and it covers every key. */
class ModelRangesTest {
    private static final Pattern ROW = Pattern.compile("^\\| `([^`]+)`(?: \\(count\\))? \\| ([^|]+) \\| ([^|]+) \\|");

    record Row(String key, String lo, String hi) {
        /** The key as --set takes it: the first element for a per-segment or per-joint row. */
        String settable() {
            return key.replace("[i]", "[0]");
        }
    }

    private static List<Row> table() throws Exception {
        String doc = Files.readString(Path.of("docs/MODEL.md"));
        String section = doc.substring(doc.indexOf("## 8. Ranges"));
        List<Row> rows = new ArrayList<>();
        for (String line : section.lines().toList()) {
            Matcher m = ROW.matcher(line);
            if (m.find()) {
                rows.add(new Row(m.group(1), m.group(2).strip(), m.group(3).strip()));
            }
        }
        return rows;
    }

    /** Loads the default model with {@code key = v}; a step longer than the control interval takes it along. */
    private static void load(String key, double v) {
        List<String> sets = new ArrayList<>(List.of(key + "=" + v));
        if (key.equals("numerics.stepMs") && v > 10) {
            sets.add(0, "numerics.controlIntervalMs=" + v);
        }
        ModelConfigs.loader().load(null, null, sets);
    }

    private static Double number(String s) {
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            return null;
        }
    }

    @Test
    void everyDocumentedBoundIsAcceptedAndAValueJustOutsideItRefusedWithTheRange() throws Exception {
        int probed = 0;
        for (Row r : table()) {
            if (r.key().equals("body.segments") || r.key().startsWith("cpg.reversals") || r.key().startsWith("cpg.omegaTurns")) {
                continue;
            }
            Double lo = number(r.lo());
            Double hi = number(r.hi());
            for (Double bound : new Double[] {lo, hi}) {
                if (bound != null) {
                    assertDoesNotThrow(() -> load(r.settable(), bound), r.key() + " = " + bound);
                    probed++;
                }
            }
            if (lo != null) {
                double below = lo == 0 ? -1e-12 : lo * (1 - 1e-3);
                ConfigException e = assertThrows(ConfigException.class, () -> load(r.settable(), below), r.key());
                assertEquals(r.settable(), e.field(), e.getMessage());
                assertEquals(lo, statedRange(e)[0], 1e-7 * Math.abs(lo), e.getMessage());
            }
            if (hi != null) {
                ConfigException e = assertThrows(ConfigException.class, () -> load(r.settable(), hi * (1 + 1e-3)), r.key());
                assertEquals(hi, statedRange(e)[1], 1e-3 * Math.abs(hi), e.getMessage());
            }
        }
        assertTrue(probed > 40, "the table was read: " + probed);
    }

    /** The [lo, hi] a refusal states. */
    private static double[] statedRange(ConfigException e) {
        Matcher m = Pattern.compile("^must be in \\[([^,]+), ([^\\]]+)\\] \\(").matcher(e.problem());
        assertTrue(m.find(), "the refusal gives the range and why: " + e.getMessage());
        return new double[] {Double.parseDouble(m.group(1)), Double.parseDouble(m.group(2))};
    }

    @Test
    void theTableHasARowForEveryNumericKeyOfTheDefaultModel() throws Exception {
        TreeSet<String> documented = new TreeSet<>();
        table().forEach(r -> documented.add(r.key()));
        TreeSet<String> keys = new TreeSet<>();
        leaves(Json.mapper().readTree(ModelConfigs.class.getResourceAsStream("/model.json")), "", keys);
        keys.removeAll(documented);
        assertEquals(new TreeSet<>(), keys, "keys of resources/model.json without a range in docs/MODEL.md §8");
    }

    @Test
    void segmentCountsOutsideTheRangeAreRefused() {
        assertThrows(ConfigException.class, () -> new Body(5e-9, List.of(new Segment(50, 24), new Segment(50, 24))));
        List<Segment> many = new ArrayList<>();
        for (int i = 0; i <= Body.MAX_SEGMENTS; i++) {
            many.add(new Segment(10, 10));
        }
        assertThrows(ConfigException.class, () -> new Body(5e-9, many));
        assertEquals(200, Body.MAX_SEGMENTS, "the table's highest count");
    }

    private static void leaves(JsonNode n, String path, TreeSet<String> out) {
        if (n.isObject()) {
            for (Iterator<Map.Entry<String, JsonNode>> it = n.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> e = it.next();
                leaves(e.getValue(), path.isEmpty() ? e.getKey() : path + "." + e.getKey(), out);
            }
        } else if (n.isArray()) {
            if (n.isEmpty()) {
                out.add(path + "[i]");
            } else {
                leaves(n.get(0), path + "[i]", out);
            }
        } else if (n.isNumber()) {
            out.add(path);
        }
    }
}
