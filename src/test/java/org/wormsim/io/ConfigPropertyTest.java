package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.Json;
import org.wormsim.base.UserException;

/**
 * Generated settings: any {@code --set key=value} of a model or analyzer key, and damaged copies of
 * the shipped model and analyzer files given as {@code --config}, either load or are refused as a
 * user error in one line naming the key or file; a value the model accepts is inside its documented
 * range (docs/MODEL.md §8, checked by ModelRangesTest).
 */
class ConfigPropertyTest {
    private static final List<String> MODEL_KEYS = leaves("/model.json");
    private static final List<String> ANALYZER_KEYS = leaves("/analyzer.json");

    @Property(tries = 1000)
    void anyModelSetLoadsOrIsRefusedInOneLineNamingTheKey(@ForAll("modelSets") List<String> sets) {
        assertLoadsOrRefuses(sets, () -> ModelConfigs.loader().load(null, null, sets));
    }

    @Property(tries = 1000)
    void anyAnalyzerSetLoadsOrIsRefusedInOneLineNamingTheKey(@ForAll("analyzerSets") List<String> sets) {
        assertLoadsOrRefuses(sets, () -> AnalyzerConfig.loader().load(null, sets));
    }

    @Property(tries = 1000)
    void aDamagedModelConfigFileLoadsOrIsRefusedInOneLineNamingIt(@ForAll long seed) throws Exception {
        damaged("/model.json", seed, f -> ModelConfigs.loader().load(null, f, List.of()));
    }

    @Property(tries = 1000)
    void aDamagedAnalyzerConfigFileLoadsOrIsRefusedInOneLineNamingIt(@ForAll long seed) throws Exception {
        damaged("/analyzer.json", seed, f -> AnalyzerConfig.loader().load(f, List.of()));
    }

    private interface Load {
        Object load(Path file);
    }

    private static void damaged(String resource, long seed, Load load) throws Exception {
        byte[] original = ConfigPropertyTest.class.getResourceAsStream(resource).readAllBytes();
        FileMutations.Mutant m = FileMutations.mutate(original, seed);
        Path f = FileMutations.scratch("config").resolve(resource.substring(1));
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description(), () -> load.load(f));
    }

    private static void assertLoadsOrRefuses(List<String> sets, Runnable load) {
        try {
            load.run();
        } catch (ConfigException e) {
            assertFalse(e.getMessage().contains("\n"), e.getMessage());
            assertTrue(sets.stream().anyMatch(s -> e.getMessage().contains(shown(s.substring(0, Math.max(0, s.indexOf('='))).trim()))
 || e.getMessage().startsWith("--set")
                    || e.getMessage().contains(": not a key (")), "names the key: " + e.getMessage() + " for " + sets);
        } catch (UserException e) {
            assertFalse(e.getMessage().contains("\n"), e.getMessage());
        } catch (RuntimeException e) {
            fail("not a user error for " + sets + ": " + e);
        }
    }

    /** A key as a one-line message shows it: control characters become '?'. */
    private static String shown(String key) {
        return key.replaceAll("[\\x00-\\x1f\\x7f-\\x9f\\u2028\\u2029]", "?");
    }

    @Provide
    Arbitrary<List<String>> modelSets() {
        return sets(MODEL_KEYS);
    }

    @Provide
    Arbitrary<List<String>> analyzerSets() {
        return sets(ANALYZER_KEYS);
    }

    private static Arbitrary<List<String>> sets(List<String> keys) {
        Arbitrary<String> key = Arbitraries.oneOf(Arbitraries.of(keys), Arbitraries.of(keys).map(k -> k + "x"),
                Arbitraries.of(keys).map(k -> k.replace(".", "..")), Arbitraries.strings().ofMaxLength(12));
        Arbitrary<String> value = Arbitraries.oneOf(
                Arbitraries.doubles().map(d -> Double.toString(d)),
                Arbitraries.of("NaN", "Infinity", "-Infinity", "1e308", "-1e308", "1e-300", "0", "-0", "4.9e-324"),
                Arbitraries.integers().map(i -> Integer.toString(i)),
                Arbitraries.of("", "true", "null", "[]", "{}", "\"x\"", "1,2", "0x10", "1e999", "local", "AUTO", "planar"),
                Arbitraries.strings().ofMaxLength(8));
        return Combinators.combine(key, value).as((k, v) -> k + "=" + v).list().ofMinSize(1).ofMaxSize(3);
    }

    /** Every dotted leaf key of a shipped settings file, an array element by its first index. */
    private static List<String> leaves(String resource) {
        try {
            List<String> out = new ArrayList<>();
            walk(Json.mapper().readTree(ConfigLoader.class.getResourceAsStream(resource)), "", out);
            assertTrue(out.size() > 10, resource);
            return out;
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private static void walk(JsonNode n, String path, List<String> out) {
        if (n.isObject()) {
            for (Iterator<Map.Entry<String, JsonNode>> it = n.fields(); it.hasNext();) {
                Map.Entry<String, JsonNode> e = it.next();
                walk(e.getValue(), path.isEmpty() ? e.getKey() : path + "." + e.getKey(), out);
            }
        } else if (n.isArray()) {
            if (!n.isEmpty()) {
                walk(n.get(0), path + "[0]", out);
            }
        } else {
            out.add(path);
        }
    }
}
