package org.wormsim.wcon;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.time.LocalDate;
import java.time.LocalDateTime;
import java.time.OffsetDateTime;
import java.time.format.DateTimeParseException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Reads WCON (Worm tracker Commons Object Notation; docs/FORMATS.md lists the rules implemented):
 * the file given and every chunk its {@code files} names, transitively, from the file's folder,
 * plain or zipped; all units converted to s and µm (px stays px); every worm id its own skeleton
 * series ({@link WconFrames}); {@code metadata} checked and carried in each series' provenance
 * ({@code wcon_metadata}, with {@code wcon_custom} and {@code wcon_record_custom} for the custom
 * {@code @} fields). Files written by wormsim carry their frame indices, frame rate, segmentation
 * and provenance in {@code @wormsim} and are read back exactly. A file that breaks a rule gives an
 * {@link InputException} naming the file, the record and the rule.
 */
public final class WconReader {
    /** What our own writer puts in {@code @wormsim}. */
    static final String OURS = "@wormsim";

    /**
     * One worm of a WCON data set.
     *
     * @param id its id as text
     * @param series its frames
     */
    public record Worm(String id, SkeletonSeries series) {
    }

    /**
     * A WCON data set.
     *
     * @param worms every worm, in order of first appearance
     * @param files every file read (the one given, then its chunks)
     */
    public record Contents(List<Worm> worms, List<Path> files) {
        /** The ids, comma separated. */
        public String ids() {
            return String.join(", ", worms.stream().map(Worm::id).toList());
        }
    }

    private WconReader() {
    }

    /** The only worm of {@code file}; a file of several worms is refused with their ids. */
    public static SkeletonSeries read(Path file) {
        Contents c = readAll(file);
        if (c.worms().size() != 1) {
            throw new InputException(file + ": holds " + c.worms().size() + " worms (ids " + c.ids()
                    + "); pick one with --id");
        }
        return c.worms().get(0).series();
    }

    /** Every worm of {@code file} and of the chunks it names. */
    public static Contents readAll(Path file) {
        Deque<Path> todo = new ArrayDeque<>(List.of(file));
        Set<Path> seen = new LinkedHashSet<>();
        WconRecords records = new WconRecords();
        WconChunk first = null;
        while (!todo.isEmpty()) {
            Path p = todo.removeFirst();
            if (!seen.add(p.toAbsolutePath().normalize())) {
                continue;
            }
            WconChunk c = WconChunk.read(p);
            if (first == null) {
                first = c;
            } else if (c.units().get("x").isPixel() != first.units().get("x").isPixel()) {
                throw broken(p, "units", "pixels in one chunk, physical lengths in another", "chunks of one data set"
                        + " use one kind of length");
            }
            records.add(c);
            todo.addAll(c.neighbours());
        }
        JsonNode root = first.root();
        JsonNode meta = metadata(file, root.get("metadata"));
        boolean legacy = meta.path("software").isTextual();
        boolean pixels = first.units().get("x").isPixel();
        List<WconRecords.Worm> worms = records.worms();
        if (worms.isEmpty()) {
            throw broken(file, "data", "holds no record", "a WCON file to measure has data records");
        }
        JsonNode ours = root.path(OURS);
        List<Worm> out = new ArrayList<>();
        for (WconRecords.Worm w : worms) {
            JsonNode own = worms.size() == 1 || w.customFields().size() == 1
                    && w.customFields().get(0).path(OURS).has("frames_without_centre_line") ? ours : null;
            Map<String, String> prov = provenance(root, meta, legacy, w, own);
            double fps = ours.path("fps").asDouble(legacy ? meta.path("fps").asDouble(Double.NaN) : Double.NaN);
            String seg = ours.path("segmentation").asText(legacy ? meta.path("segmentation").asText("wcon") : "wcon");
            try {
                out.add(new Worm(w.id(), WconFrames.series(w, pixels, fps, seg, prov, own)));
            } catch (IllegalArgumentException e) {
                throw new InputException(file + ": id '" + w.id() + "': " + e.getMessage());
            }
        }
        return new Contents(out, List.copyOf(seen));
    }

    /**
     * What a series read from WCON says of its source, for output files: {@code id}, and
     * {@code software}, {@code metadata}, {@code custom} (top-level {@code @} fields) and
     * {@code record_custom} (the worm's records' {@code @} fields) where the file had them.
     */
    public static ObjectNode describe(String id, Map<String, String> provenance) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("id", id);
        if (provenance.containsKey("source_software")) {
            o.put("software", provenance.get("source_software"));
        }
        for (String[] k : new String[][] {{"wcon_metadata", "metadata"}, {"wcon_custom", "custom"},
            {"wcon_record_custom", "record_custom"}}) {
            if (provenance.containsKey(k[0])) {
                o.set(k[1], parse(provenance.get(k[0])));
            }
        }
        return o;
    }

    /** The failure of a WCON rule, as one line naming file, place and rule. */
    static InputException broken(Path file, String where, String what, String rule) {
        return new InputException(file + ": " + where + ": " + what + " (WCON rule: " + rule + ")");
    }

    private static JsonNode metadata(Path file, JsonNode meta) {
        if (meta == null || meta.isNull()) {
            return JsonNodeFactory.instance.objectNode();
        }
        if (!meta.isObject()) {
            throw broken(file, "metadata", "is not an object", "metadata is an object");
        }
        JsonNode sw = meta.get("software");
        boolean legacy = sw != null && sw.isTextual() && sw.asText().startsWith("wormsim ");
        if (sw != null && !legacy) {
            List<JsonNode> list = new ArrayList<>();
            if (sw.isArray()) {
                sw.forEach(list::add);
            } else {
                list.add(sw);
            }
            for (JsonNode s : list) {
                if (!s.isObject() || (s.has("name") && !s.get("name").isTextual())
                        || (s.has("version") && !(s.get("version").isTextual() || s.get("version").isNumber()))) {
                    throw broken(file, "metadata.software", "is " + s.getNodeType().name().toLowerCase(java.util.Locale.ROOT)
                            + " " + s, "software is an object {name, version, …} or an array of them");
                }
            }
        }
        JsonNode ts = meta.get("timestamp");
        if (ts != null && !(ts.isTextual() && isoTime(ts.asText()))) {
            throw broken(file, "metadata.timestamp", ts + " is not a date and time",
                    "timestamp is ISO 8601, e.g. 2012-04-23T18:25:43.511Z");
        }
        return meta;
    }

    private static boolean isoTime(String s) {
        for (java.util.function.Consumer<String> parse : List.<java.util.function.Consumer<String>>of(OffsetDateTime::parse,
                LocalDateTime::parse, LocalDate::parse)) {
            try {
                parse.accept(s);
                return true;
            } catch (DateTimeParseException e) {
                // try the next form
            }
        }
        return false;
    }

    private static Map<String, String> provenance(JsonNode root, JsonNode meta, boolean legacy, WconRecords.Worm w,
            JsonNode ours) {
        Map<String, String> p = new LinkedHashMap<>();
        if (ours != null && ours.path("provenance").isObject()) {
            ours.get("provenance").fields().forEachRemaining(e -> p.put(e.getKey(), e.getValue().asText()));
            if (ours.has("settings")) {
                p.put("settings", compact(ours.get("settings")));
            }
        } else if (legacy) {
            meta.fields().forEachRemaining(e -> {
                if (!List.of("software", "segmentation", "fps").contains(e.getKey())) {
                    p.put(e.getKey(), e.getValue().asText());
                }
            });
        }
        p.put("source_format", "wcon");
        p.put("wcon_id", w.id());
        if (meta.has("software")) {
            p.put("source_software", software(meta.get("software")));
        }
        if (!legacy && ours == null) {
            p.putIfAbsent("frame_of_reference", "plate (WCON positions)");
        }
        ObjectNode m = meta.deepCopy();
        if (!legacy && !m.isEmpty()) {
            p.put("wcon_metadata", compact(m));
        }
        ObjectNode custom = JsonNodeFactory.instance.objectNode();
        root.fields().forEachRemaining(e -> {
            if (e.getKey().startsWith("@") && !e.getKey().equals(OURS)) {
                custom.set(e.getKey(), e.getValue());
            }
        });
        if (!custom.isEmpty()) {
            p.put("wcon_custom", compact(custom));
        }
        ArrayNode rec = JsonNodeFactory.instance.arrayNode();
        for (ObjectNode o : w.customFields()) {
            ObjectNode c = o.deepCopy();
            c.remove(OURS);
            if (!c.isEmpty()) {
                rec.add(c);
            }
        }
        if (!rec.isEmpty()) {
            p.put("wcon_record_custom", compact(rec));
        }
        return p;
    }

    /** "name version" of each software entry, joined by "; ". */
    private static String software(JsonNode sw) {
        if (sw.isTextual()) {
            return sw.asText();
        }
        List<String> names = new ArrayList<>();
        for (JsonNode s : sw.isArray() ? sw : JsonNodeFactory.instance.arrayNode().add(sw)) {
            names.add((s.path("name").asText("?") + " " + s.path("version").asText("")).trim());
        }
        return String.join("; ", names);
    }

    static String compact(JsonNode n) {
        try {
            return Json.mapper().writer().without(com.fasterxml.jackson.databind.SerializationFeature.INDENT_OUTPUT)
                    .writeValueAsString(n);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Parses JSON text kept in a provenance entry. */
    static JsonNode parse(String json) {
        try {
            return Json.mapper().readTree(json);
        } catch (IOException e) {
            return JsonNodeFactory.instance.textNode(json);
        }
    }
}
