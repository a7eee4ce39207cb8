package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.wormsim.base.ConfigException;

/** The ranges table of docs/ANALYZER.md ("Ranges") is what the analyzer's settings enforce. */
class AnalyzerRangesTest {
    private static final Pattern ROW = Pattern.compile("^\\| `([a-z]+\\.[A-Za-z.]+)` \\| ([^|]+) \\| ([^|]+) \\|");

    private static void load(String key, String v) {
        AnalyzerConfig.loader().load(null, List.of(key + "=" + v));
    }

    private static Double number(String s) {
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            return null;
        }
    }

    /** Whole-number keys take whole numbers; an odd block side stays odd. */
    private static String value(String key, double v) {
        boolean whole = List.of("region.openingRadiusPx", "region.minAreaPx", "shape.minHoleRadiusPx",
                "tracking.searchMarginPx", "stage.marginPx", "threshold.adaptive.blockSize").contains(key);
        return whole ? Long.toString((long) v) : Double.toString(v);
    }

    @Test
    void everyDocumentedBoundIsAcceptedAndAValueJustOutsideItRefused() throws Exception {
        String doc = Files.readString(Path.of("docs/ANALYZER.md"));
        String section = doc.substring(doc.indexOf("### Ranges"));
        section = section.substring(0, section.indexOf("\n## "));
        int probed = 0;
        List<String> keys = new ArrayList<>();
        for (String line : section.lines().toList()) {
            Matcher m = ROW.matcher(line);
            if (!m.find()) {
                continue;
            }
            String key = m.group(1);
            keys.add(key);
            Double lo = number(m.group(2).strip());
            Double hi = number(m.group(3).strip());
            boolean whole = value(key, 1.5).equals("1");
            if (lo != null) {
                assertDoesNotThrow(() -> load(key, value(key, lo)), key + " = " + lo);
                double below = whole ? lo - 1 : lo == 0 ? -1e-9 : lo * 0.999;
                ConfigException e = assertThrows(ConfigException.class, () -> load(key, value(key, below)), key);
                assertTrue(e.getMessage().startsWith(key + ": "), e.getMessage());
                probed++;
            }
            if (hi != null) {
                assertDoesNotThrow(() -> load(key, value(key, hi)), key + " = " + hi);
                double above = whole ? hi + 2 : hi * 1.001;
                ConfigException e = assertThrows(ConfigException.class, () -> load(key, value(key, above)), key);
                assertTrue(e.getMessage().startsWith(key + ": "), e.getMessage());
                probed++;
            }
        }
        assertEquals(34, keys.size(), "rows read: " + keys);
        assertEquals(56, probed, "bounds probed (the rows with a number on each side)");
    }
}
