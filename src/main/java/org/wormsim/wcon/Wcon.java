package org.wormsim.wcon;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.Json;
import org.wormsim.base.Version;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Writes WCON (Worm tracker Commons Object Notation, Javer et al. 2018; docs/FORMATS.md): units t
 * in s and x, y in um (or the non-standard "pixels" when no pixel size is known), {@code metadata} with
 * {@code software} {name, version} (after the source's software, and with the source's other
 * metadata, when the frames came from a WCON file), and one {@code data} record of id, t[], x[][],
 * y[][] (x[], y[] of single positions for a centroid-only series) and head ("L": first point is
 * the head; "?": unknown), every value at full double precision. Frames without a centre line are
 * left out of {@code data} (coiled frames, which have one, are in it); our frame rate,
 * segmentation, provenance and settings, every frame's index, the statuses of the frames left out
 * and, where any is not ok, of those in {@code data}, and the pose fit's residuals where known go
 * in custom {@code @wormsim} objects, and the source's custom fields are written back. A name
 * ending {@code .wcon.zip} gives a zip archive holding the one WCON file.
 */
public final class Wcon {
    /** Which end of each point list is the head, in WCON's terms. */
    public enum Head {
        /** The first point is the head. */
        L,
        /** Not known. */
        UNKNOWN
    }

    /** Provenance keys that the reader adds and the writer puts back where they came from. */
    private static final Set<String> FROM_SOURCE = Set.of("source_format", "wcon_id", "wcon_metadata", "wcon_custom",
            "wcon_record_custom", "source_software");

    private Wcon() {
    }

    public static void write(Path file, SkeletonSeries s, Head head) throws IOException {
        write(file, s, head, null);
    }

    /** As {@link #write(Path, SkeletonSeries, Head)}, with the resolved settings that made the frames. */
    public static void write(Path file, SkeletonSeries s, Head head, JsonNode settings) throws IOException {
        save(file, toJson(s.unit(), s.fps(), s.segmentation(), s.provenance(), s.frames(), null, head, settings));
    }

    /**
     * Writes frames whose point counts may differ (e.g. the analyzer's pixel paths, which
     * {@link SkeletonSeries} cannot hold).
     */
    public static void writeFrames(Path file, LengthUnit unit, double fps, String segmentation,
            Map<String, String> provenance, List<SkeletonFrame> frames, Head head) throws IOException {
        writeFrames(file, unit, fps, segmentation, provenance, frames, null, head);
    }

    /**
     * As {@link #writeFrames(Path, LengthUnit, double, String, Map, List, Head)}, with the pose
     * fit's residual of each frame ({@code residuals[i]} that of {@code frames.get(i)}, NaN on
     * frames the fit did not see; e.g. {@link org.wormsim.skeleton.CentreLineFrame#residual()}).
     */
    public static void writeFrames(Path file, LengthUnit unit, double fps, String segmentation,
            Map<String, String> provenance, List<SkeletonFrame> frames, double[] residuals, Head head) throws IOException {
        if (residuals != null && residuals.length != frames.size()) {
            throw new IllegalArgumentException(residuals.length + " residuals for " + frames.size() + " frames");
        }
        save(file, toJson(unit, fps, segmentation, provenance, frames, residuals, head, null));
    }

    /** The file name for a WCON output: {@code stem.wcon}, or {@code stem.wcon.zip} when zipped. */
    /** Ending of a zipped WCON file (one WCON document per zip entry, read as chunks of one recording). */
    public static final String ZIP_SUFFIX = WconChunk.ZIP_SUFFIX;

    public static String fileName(String stem, boolean zip) {
        return stem + (zip ? WconChunk.ZIP_SUFFIX : ".wcon");
    }

    private static void save(Path file, ObjectNode root) throws IOException {
        String name = file.getFileName().toString();
        if (!name.endsWith(WconChunk.ZIP_SUFFIX)) {
            AtomicFile.writeJson(file, root);
            return;
        }
        byte[] bytes = Json.mapper().writeValueAsBytes(root);
        AtomicFile.write(file, out -> {
            ZipOutputStream zip = new ZipOutputStream(out);
            ZipEntry e = new ZipEntry(name.substring(0, name.length() - ".zip".length()));
            e.setTimeLocal(LocalDateTime.of(1980, 1, 1, 0, 0));
            zip.putNextEntry(e);
            zip.write(bytes);
            zip.write('\n');
            zip.closeEntry();
            zip.finish();
        });
    }

    static ObjectNode toJson(SkeletonSeries s, Head head) {
        return toJson(s.unit(), s.fps(), s.segmentation(), s.provenance(), s.frames(), null, head, null);
    }

    private static ObjectNode toJson(LengthUnit unit, double fps, String segmentation, Map<String, String> provenance,
            List<SkeletonFrame> frames, double[] residuals, Head head, JsonNode settings) {
        ObjectNode root = header(unit, fps, segmentation, provenance, settings);
        ObjectNode ours = (ObjectNode) root.get(WconReader.OURS);
        ObjectNode rec = record(root.putArray("data"), provenance.getOrDefault("wcon_id", "1"), frames, residuals, head,
                ours.putObject("frames_without_centre_line"));
        JsonNode recCustom = source(provenance, "wcon_record_custom");
        if (recCustom != null && recCustom.isArray() && recCustom.size() == 1) {
            ObjectNode own = (ObjectNode) rec.remove(WconReader.OURS);
            recCustom.get(0).fields().forEachRemaining(e -> rec.set(e.getKey(), e.getValue()));
            rec.set(WconReader.OURS, own);
        } else if (recCustom != null && recCustom.isArray()) {
            ours.set("source_record_fields", recCustom);
        }
        return root;
    }

    /**
     * One worm of a file of several ({@link #writeWorms}): its WCON id, frames, pose-fit residuals
     * (or null) and the custom fields of its records when it was read from WCON (the series'
     * provenance {@code wcon_record_custom}, or null).
     */
    public record WormFrames(String id, List<SkeletonFrame> frames, double[] residuals, String recordCustom) {
        /** A worm without custom record fields. */
        public WormFrames(String id, List<SkeletonFrame> frames, double[] residuals) {
            this(id, frames, residuals, null);
        }

        public WormFrames {
            if (id == null || id.isBlank() || frames == null) {
                throw new IllegalArgumentException("a worm needs an id and its frames");
            }
            if (residuals != null && residuals.length != frames.size()) {
                throw new IllegalArgumentException(residuals.length + " residuals for " + frames.size() + " frames");
            }
            frames = List.copyOf(frames);
        }
    }

    /**
     * Writes several worms into one file, one {@code data} record each in the given order, as the
     * tracker-commons format has a plate: each record's frames without a centre line go in its own
     * {@code @wormsim.frames_without_centre_line}. The ids must differ.
     */
    public static void writeWorms(Path file, LengthUnit unit, double fps, String segmentation,
            Map<String, String> provenance, List<WormFrames> worms, Head head) throws IOException {
        if (worms.isEmpty() || worms.stream().map(WormFrames::id).distinct().count() != worms.size()) {
            throw new IllegalArgumentException("need at least one worm, with distinct ids");
        }
        ObjectNode root = header(unit, fps, segmentation, provenance, null);
        ArrayNode data = root.putArray("data");
        for (WormFrames w : worms) {
            ObjectNode missing = JsonNodeFactory.instance.objectNode();
            ObjectNode rec = record(data, w.id(), w.frames(), w.residuals(), head, missing);
            ObjectNode own = (ObjectNode) rec.remove(WconReader.OURS);
            own.set("frames_without_centre_line", missing);
            JsonNode custom = w.recordCustom() == null ? null : WconReader.parse(w.recordCustom());
            if (custom != null && custom.isArray() && custom.size() == 1) {
                custom.get(0).fields().forEachRemaining(e -> rec.set(e.getKey(), e.getValue()));
            } else if (custom != null && custom.isArray()) {
                own.set("source_record_fields", custom);
            }
            rec.set(WconReader.OURS, own);
        }
        save(file, root);
    }

    /** The file's units, metadata and top-level {@code @wormsim} object (frame rate, segmentation, provenance, settings). */
    private static ObjectNode header(LengthUnit unit, double fps, String segmentation, Map<String, String> provenance,
            JsonNode settings) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        ObjectNode units = root.putObject("units");
        String u = unit == LengthUnit.UM ? "um" : "pixels";
        units.put("t", "s");
        units.put("x", u);
        units.put("y", u);
        root.set("metadata", metadata(provenance));
        ObjectNode ours = root.putObject(WconReader.OURS);
        ours.put("fps", fps);
        ours.put("segmentation", segmentation);
        ObjectNode prov = ours.putObject("provenance");
        provenance.forEach((k, v) -> {
            if (!FROM_SOURCE.contains(k) && !k.equals("settings")) {
                prov.put(k, v);
            }
        });
        if (settings != null) {
            ours.set("settings", settings);
        } else if (provenance.containsKey("settings")) {
            ours.set("settings", WconReader.parse(provenance.get("settings")));
        }
        JsonNode custom = source(provenance, "wcon_custom");
        if (custom != null && custom.isObject()) {
            custom.fields().forEachRemaining(e -> root.set(e.getKey(), e.getValue()));
        }
        return root;
    }

    /**
     * Adds one worm's record to {@code data}: id, t, x, y, head and its {@code @wormsim} frame
     * indices (statuses and residuals where needed); frames without a line go into {@code missing}.
     */
    private static ObjectNode record(ArrayNode data, String id, List<SkeletonFrame> frames, double[] residuals,
            Head head, ObjectNode missing) {
        ArrayNode mFrame = missing.putArray("frame");
        ArrayNode mT = missing.putArray("t");
        ArrayNode mStatus = missing.putArray("status");
        ArrayNode mResidual = fitted(frames, residuals, false) ? missing.putArray("residual") : null;
        ObjectNode rec = data.addObject();
        rec.put("id", id);
        ArrayNode t = rec.putArray("t");
        ArrayNode xs = rec.putArray("x");
        ArrayNode ys = rec.putArray("y");
        ObjectNode recOurs = JsonNodeFactory.instance.objectNode();
        ArrayNode index = recOurs.putArray("frame");
        ArrayNode status = frames.stream().anyMatch(fr -> fr.hasLine() && !fr.ok()) ? recOurs.putArray("status") : null;
        ArrayNode residual = fitted(frames, residuals, true) ? recOurs.putArray("residual") : null;
        for (int k = 0; k < frames.size(); k++) {
            SkeletonFrame fr = frames.get(k);
            double res = residuals == null || !fr.status().fitted() ? Double.NaN : residuals[k];
            if (!fr.hasLine()) {
                mFrame.add(fr.index());
                mT.add(fr.timeS());
                mStatus.add(fr.status().token());
                addOrNull(mResidual, res);
                continue;
            }
            t.add(fr.timeS());
            index.add(fr.index());
            if (status != null) {
                status.add(fr.status().token());
            }
            addOrNull(residual, res);
            Spine sp = fr.spine();
            if (sp.size() == 1) {
                xs.add(sp.x(0));
                ys.add(sp.y(0));
                continue;
            }
            ArrayNode x = xs.addArray();
            ArrayNode y = ys.addArray();
            for (int i = 0; i < sp.size(); i++) {
                x.add(sp.x(i));
                y.add(sp.y(i));
            }
        }
        rec.put("head", head == Head.L ? "L" : "?");
        rec.set(WconReader.OURS, recOurs);
        return rec;
    }

    /** Whether a residual is known for a fitted frame with a line ({@code line}) or without one. */
    private static boolean fitted(List<SkeletonFrame> frames, double[] residuals, boolean line) {
        for (int k = 0; residuals != null && k < frames.size(); k++) {
            SkeletonFrame fr = frames.get(k);
            if (fr.status().fitted() && fr.hasLine() == line && Double.isFinite(residuals[k])) {
                return true;
            }
        }
        return false;
    }

    /** Adds {@code v} to {@code a} when there is an array: null when not finite. */
    private static void addOrNull(ArrayNode a, double v) {
        if (a != null && Double.isFinite(v)) {
            a.add(v);
        } else if (a != null) {
            a.addNull();
        }
    }

    /**
     * The specification's metadata: the source's (when the frames came from WCON) with our
     * software after the source's.
     */
    private static ObjectNode metadata(Map<String, String> provenance) {
        JsonNode src = source(provenance, "wcon_metadata");
        ObjectNode meta = src != null && src.isObject() ? ((ObjectNode) src).deepCopy() : JsonNodeFactory.instance.objectNode();
        JsonNode before = meta.remove("software");
        ObjectNode ours = JsonNodeFactory.instance.objectNode();
        ours.put("name", "wormsim");
        ours.put("version", Version.get());
        if (before == null) {
            meta.set("software", ours);
        } else {
            ArrayNode list = meta.putArray("software");
            for (JsonNode sw : before.isArray() ? before : JsonNodeFactory.instance.arrayNode().add(before)) {
                if (!sw.path("name").asText().equals("wormsim")) {
                    list.add(sw);
                }
            }
            list.add(ours);
        }
        return meta;
    }

    private static JsonNode source(Map<String, String> provenance, String key) {
        String v = provenance.get(key);
        return v == null ? null : WconReader.parse(v);
    }
}
