package org.wormsim.io;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Writes WCON (Worm tracker Commons Object Notation, Javer et al. 2018): a JSON object with
 * {@code units} for t, x, y and one {@code data} record of id, t[], x[][], y[][] and {@code head}
 * ("L": the first point is the head; "?": unknown). Frames without a centre line are left out of
 * {@code data}; {@code metadata} carries the provenance.
 */
public final class Wcon {
    /** Which end of each point list is the head, in WCON's terms. */
    public enum Head {
        /** The first point is the head. */
        L,
        /** Not known. */
        UNKNOWN
    }

    private Wcon() {
    }

    public static void write(Path file, SkeletonSeries s, Head head) throws IOException {
        ObjectNode root = toJson(s, head);
        AtomicFile.writeJson(file, root);
    }

    /**
     * Writes frames whose point counts may differ (e.g. the analyzer's pixel paths, which
     * {@link SkeletonSeries} cannot hold).
     */
    public static void writeFrames(Path file, LengthUnit unit, double fps, String segmentation,
            Map<String, String> provenance, List<SkeletonFrame> frames, Head head) throws IOException {
        ObjectNode root = toJson(unit, fps, segmentation, provenance, frames, head);
        AtomicFile.writeJson(file, root);
    }

    static ObjectNode toJson(SkeletonSeries s, Head head) {
        return toJson(s.unit(), s.fps(), s.segmentation(), s.provenance(), s.frames(), head);
    }

    private static ObjectNode toJson(LengthUnit unit, double fps, String segmentation, Map<String, String> provenance,
            List<SkeletonFrame> frames, Head head) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        ObjectNode units = root.putObject("units");
        String u = unit == LengthUnit.UM ? "um" : "pixels";
        units.put("t", "s");
        units.put("x", u);
        units.put("y", u);
        ObjectNode meta = root.putObject("metadata");
        meta.put("software", "wormsim " + Version.get());
        meta.put("segmentation", segmentation);
        meta.put("fps", fps);
        for (Map.Entry<String, String> e : provenance.entrySet()) {
            meta.put(e.getKey(), e.getValue());
        }
        ArrayNode data = root.putArray("data");
        ObjectNode rec = data.addObject();
        rec.put("id", "1");
        ArrayNode t = rec.putArray("t");
        ArrayNode xs = rec.putArray("x");
        ArrayNode ys = rec.putArray("y");
        for (SkeletonFrame fr : frames) {
            if (!fr.ok()) {
                continue;
            }
            t.add(round(fr.timeS(), 6));
            Spine sp = fr.spine();
            ArrayNode x = xs.addArray();
            ArrayNode y = ys.addArray();
            for (int i = 0; i < sp.size(); i++) {
                x.add(round(sp.x(i), 3));
                y.add(round(sp.y(i), 3));
            }
        }
        rec.put("head", head == Head.L ? "L" : "?");
        return root;
    }

    private static double round(double v, int digits) {
        return Double.parseDouble(Decimal.format(v, digits));
    }
}
