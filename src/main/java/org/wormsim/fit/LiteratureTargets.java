package org.wormsim.fit;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.model.MediumChoice;

/**
 * Reads published values as fit targets (docs/FIT.md, "Targets"): one JSON object
 * <pre>
 *   {"name": …, "source": …, "medium": "fluid:121.6", "features": {"frequency_hz": {"mean": 1.38, "sd": 0.14}, …}}
 * </pre>
 * or, for a curve measured across media, {@code {"name", "source", "points": [{"medium", "features"}, …]}},
 * one target per point. {@code medium} ({@code agar}, {@code water} or {@code fluid:ETA}, as
 * {@code --medium} reads it) says where the value was measured and so where the model is run to be
 * compared with it; without it the model runs in its own medium.
 */
final class LiteratureTargets {
    private LiteratureTargets() {
    }

    /** Every target of the file {@code f}; throws an {@link InputException} naming the field at fault. */
    static List<Target> load(Path f) {
        JsonNode root = Json.readFile(f);
        if (root == null || !root.isObject()) {
            throw new InputException(f + ": a literature target must be a JSON object with \"features\" or \"points\"");
        }
        String name = root.path("name").asText(stem(f));
        String source = root.path("source").asText("");
        JsonNode points = root.get("points");
        if (points == null) {
            return List.of(target(f, "", name, source, root));
        }
        if (!points.isArray() || points.isEmpty()) {
            throw new InputException(f + ": points: needs a non-empty array of {\"medium\", \"features\"}");
        }
        List<Target> out = new ArrayList<>();
        for (int i = 0; i < points.size(); i++) {
            JsonNode p = points.get(i);
            String where = "points[" + i + "].";
            if (!p.isObject() || !p.has("medium")) {
                throw new InputException(f + ": " + where + "medium: each point names its medium (agar, water or fluid:ETA)");
            }
            out.add(target(f, where, name, source, p));
        }
        return out;
    }

    private static Target target(Path f, String where, String name, String source, JsonNode node) {
        MediumChoice medium = medium(f, where, node.get("medium"));
        JsonNode features = node.get("features");
        if (features == null || !features.isObject() || features.isEmpty()) {
            throw new InputException(f + ": " + where + "features: literature target needs a non-empty \"features\""
                    + " object, e.g. {\"features\": {\"frequency_hz\": {\"mean\": 0.36, \"sd\": 0.08}}}");
        }
        Map<Feature, Goal> goals = new EnumMap<>(Feature.class);
        Iterator<Map.Entry<String, JsonNode>> it = features.fields();
        while (it.hasNext()) {
            Map.Entry<String, JsonNode> e = it.next();
            String key = where + "features." + e.getKey();
            Feature feat = Feature.named(e.getKey());
            if (feat == null || feat.profile() || feat == Feature.PATH || feat.turn()) {
                throw new InputException(f + ": " + key + ": unknown feature (known: frequency_hz,"
                        + " wavelength_body_lengths, amplitude_pct, forward_speed_um_per_s, forward_speed_body_lengths_per_s)");
            }
            JsonNode mean = e.getValue().get("mean");
            JsonNode sd = e.getValue().get("sd");
            if (mean == null || !mean.isNumber() || !Double.isFinite(mean.asDouble()) || sd == null || !sd.isNumber()
                    || !(sd.asDouble() > 0) || !Double.isFinite(sd.asDouble())) {
                throw new InputException(f + ": " + key + ": needs numbers \"mean\" and \"sd\" > 0");
            }
            goals.put(feat, Goal.scalar(mean.asDouble(), sd.asDouble(), "literature sd"));
        }
        String in = medium == null ? "" : " in " + medium;
        return new Target(medium == null ? name : name + " @ " + medium,
                "literature values" + (source.isEmpty() ? "" : " (" + source + ")") + in, goals, Map.of(),
                Sampling.ANY, null, null, medium);
    }

    private static MediumChoice medium(Path f, String where, JsonNode m) {
        if (m == null) {
            return null;
        }
        try {
            if (!m.isTextual()) {
                throw new IllegalArgumentException("expected a string: agar, water or fluid:ETA");
            }
            return MediumChoice.parse(m.asText());
        } catch (IllegalArgumentException e) {
            throw new InputException(f + ": " + where + "medium: " + e.getMessage());
        }
    }

    private static String stem(Path f) {
        String n = f.getFileName().toString();
        return n.endsWith(".json") ? n.substring(0, n.length() - ".json".length()) : n;
    }
}
