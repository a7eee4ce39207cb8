package org.wormsim.wcon;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.base.InputException;

/**
 * The {@code data} records of WCON chunks as time points per worm: each record's id (a string, or
 * a number taken as its text), t (one time, or an array), x and y (per time a point list or a
 * single point; null for none), offsets ox, oy (one value, or one per time) added to x, y, cx and
 * cy, centroids cx, cy, and head ("L", "R", "?") — converted to s and µm (or px). Records of one
 * id are merged in time order; a time given twice must carry the same data, else the records
 * conflict.
 */
final class WconRecords {
    /** Two times closer than this, relative to the larger (and in s at least this), are the same. */
    private static final double SAME_TIME = 1e-9;

    /**
     * One time of one worm, converted.
     *
     * @param timeS time, s
     * @param xy interleaved points (µm or px) with offsets applied, or null when the record has none
     * @param cx centroid x with offset, or NaN
     * @param cy centroid y with offset, or NaN
     * @param head "L", "R" or "?"
     * @param where the file and record it came from, for messages
     */
    record Point(double timeS, double[] xy, double cx, double cy, String head, String where) {
        boolean sameData(Point o) {
            return close(cx, o.cx) && close(cy, o.cy) && head.equals(o.head)
                    && (xy == null ? o.xy == null : o.xy != null && xy.length == o.xy.length && allClose(xy, o.xy));
        }
    }

    /** One worm's time points in time order, and the custom fields of its records. */
    record Worm(String id, List<Point> points, List<ObjectNode> customFields) {
    }

    private final Map<String, List<Point>> byId = new LinkedHashMap<>();
    private final Map<String, List<ObjectNode>> custom = new LinkedHashMap<>();

    /** Adds every record of {@code chunk}. */
    void add(WconChunk chunk) {
        JsonNode data = chunk.root().get("data");
        if (data == null || data.isNull()) {
            return;
        }
        if (data.isObject()) {
            add(chunk, data, "data");
        } else if (data.isArray()) {
            for (int k = 0; k < data.size(); k++) {
                add(chunk, data.get(k), "data[" + k + "]");
            }
        } else {
            throw WconReader.broken(chunk.file(), "data", "is neither a record nor an array of records",
                    "data is a record or an array of records");
        }
    }

    /** Every worm, in order of first appearance, its points merged and checked. */
    List<Worm> worms() {
        List<Worm> out = new ArrayList<>();
        for (Map.Entry<String, List<Point>> e : byId.entrySet()) {
            List<Point> pts = new ArrayList<>(e.getValue());
            pts.sort((a, b) -> Double.compare(a.timeS(), b.timeS()));
            List<Point> merged = new ArrayList<>();
            for (Point p : pts) {
                Point last = merged.isEmpty() ? null : merged.get(merged.size() - 1);
                if (last != null && Math.abs(p.timeS() - last.timeS()) <= SAME_TIME * Math.max(1, Math.abs(p.timeS()))) {
                    if (!p.sameData(last)) {
                        throw new InputException(last.where() + " and " + p.where() + ": both give t = " + p.timeS()
                                + " s with different data (WCON rule: records of one worm may repeat a time only with"
                                + " the same data)");
                    }
                    continue;
                }
                merged.add(p);
            }
            out.add(new Worm(e.getKey(), merged, custom.get(e.getKey())));
        }
        return out;
    }

    private void add(WconChunk chunk, JsonNode rec, String at) {
        Path f = chunk.file();
        if (!rec.isObject()) {
            throw WconReader.broken(f, at, "is not an object", "each data record is an object");
        }
        ObjectNode own = JsonNodeFactory.instance.objectNode();
        for (Iterator<Map.Entry<String, JsonNode>> it = rec.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            if (e.getKey().startsWith("@")) {
                own.set(e.getKey(), e.getValue());
            }
        }
        JsonNode idNode = rec.get("id");
        if (idNode == null || !(idNode.isTextual() || idNode.isNumber())) {
            throw WconReader.broken(f, at, idNode == null ? "no 'id'" : "'id' is neither a string nor a number",
                    "every record has an id, a string or a number");
        }
        String id = idNode.isIntegralNumber() ? idNode.bigIntegerValue().toString() : idNode.asText();
        String where = f + ": " + at + " (id '" + id + "')";
        JsonNode t = rec.get("t");
        if (t == null || !(t.isNumber() || t.isArray())) {
            throw broken(where, t == null ? "no 't'" : "'t' is neither a number nor an array", "every record has t");
        }
        int n = t.isArray() ? t.size() : 1;
        Map<String, WconUnits.Unit> u = chunk.units();
        List<Point> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            JsonNode ti = t.isArray() ? t.get(i) : t;
            if (!ti.isNumber()) {
                throw broken(where, "t[" + i + "] is not a number", "times are numbers");
            }
            String here = t.isArray() ? "t[" + i + "]" : "t";
            double[] xy = positions(where, here, rec, t.isArray(), i, u);
            double ox = perTime(where, rec, "ox", t.isArray(), i, n, u, 0);
            double oy = perTime(where, rec, "oy", t.isArray(), i, n, u, 0);
            double cx = perTime(where, rec, "cx", t.isArray(), i, n, u, Double.NaN) + ox;
            double cy = perTime(where, rec, "cy", t.isArray(), i, n, u, Double.NaN) + oy;
            if (xy != null) {
                for (int k = 0; k < xy.length; k += 2) {
                    xy[k] += ox;
                    xy[k + 1] += oy;
                }
            }
            String head = head(where, rec.get("head"), t.isArray(), i, n);
            double timeS = u.get("t").toSi(ti.asDouble());
            if (!Double.isFinite(timeS) || !finite(xy) || Double.isInfinite(cx) || Double.isInfinite(cy)) {
                throw broken(where, here + ": a time, position, offset or centroid is too large", "values are finite numbers");
            }
            out.add(new Point(timeS, xy, cx, cy, head, where + " " + here));
        }
        byId.computeIfAbsent(id, k -> new ArrayList<>()).addAll(out);
        List<ObjectNode> c = custom.computeIfAbsent(id, k -> new ArrayList<>());
        if (!own.isEmpty()) {
            c.add(own);
        }
    }

    /** x and y at time i as interleaved converted points, or null where the record gives none. */
    private static double[] positions(String where, String here, JsonNode rec, boolean series, int i,
            Map<String, WconUnits.Unit> u) {
        JsonNode xs = rec.get("x");
        JsonNode ys = rec.get("y");
        if (xs == null || ys == null) {
            throw broken(where, "no '" + (xs == null ? "x" : "y") + "'", "every record has x and y");
        }
        JsonNode x = xs;
        JsonNode y = ys;
        if (series) {
            if (!xs.isArray() || !ys.isArray() || xs.size() != rec.get("t").size() || ys.size() != xs.size()) {
                throw broken(where, "x and y must be arrays of " + rec.get("t").size() + " entries, one per time in t (x "
                        + describe(xs) + ", y " + describe(ys) + ")", "x and y give one entry per time in t");
            }
            x = xs.get(i);
            y = ys.get(i);
        }
        if (x.isNull() && y.isNull()) {
            return null;
        }
        if (x.isNumber() && y.isNumber()) {
            return new double[] {length(u.get("x"), x.asDouble()), length(u.get("y"), y.asDouble())};
        }
        if (!x.isArray() || !y.isArray() || x.size() != y.size()) {
            throw broken(where, here + ": x and y must both be a number or arrays of one length (x " + describe(x)
                    + ", y " + describe(y) + ")", "x and y have the same shape at every time");
        }
        double[] xy = new double[2 * x.size()];
        for (int k = 0; k < x.size(); k++) {
            if (x.get(k).isNull() || y.get(k).isNull()) {
                return null;
            }
            if (!x.get(k).isNumber() || !y.get(k).isNumber()) {
                throw broken(where, here + ": point " + k + " is not a number", "positions are numbers");
            }
            xy[2 * k] = length(u.get("x"), x.get(k).asDouble());
            xy[2 * k + 1] = length(u.get("y"), y.get(k).asDouble());
        }
        return xy.length == 0 ? null : xy;
    }

    /** An ox/oy/cx/cy value at time i: one value for all, or one per time; {@code absent} when not given or null. */
    private static double perTime(String where, JsonNode rec, String key, boolean series, int i, int n,
            Map<String, WconUnits.Unit> u, double absent) {
        JsonNode v = rec.get(key);
        if (v == null || v.isNull()) {
            return absent;
        }
        if (v.isArray()) {
            if (!series || v.size() != n) {
                throw broken(where, "'" + key + "' has " + v.size() + " entries for " + n + " times",
                        key + " is one number, or one per time in t");
            }
            v = v.get(i);
            if (v.isNull()) {
                return absent;
            }
        }
        if (!v.isNumber()) {
            throw broken(where, "'" + key + "' is not a number", key + " is one number, or one per time in t");
        }
        return length(u.get(key), v.asDouble());
    }

    private static String head(String where, JsonNode h, boolean series, int i, int n) {
        if (h == null || h.isNull()) {
            return "L";
        }
        if (h.isArray()) {
            if (!series || h.size() != n) {
                throw broken(where, "'head' has " + h.size() + " entries for " + n + " times",
                        "head is one value, or one per time in t");
            }
            h = h.get(i);
        }
        String s = h.asText();
        if (!h.isTextual() || !(s.equals("L") || s.equals("R") || s.equals("?"))) {
            throw broken(where, "head '" + h + "'", "head is \"L\" (first point), \"R\" (last point) or \"?\"");
        }
        return s;
    }

    /** µm from a physical length unit; pixels stay pixels. */
    private static double length(WconUnits.Unit u, double v) {
        return u.isPixel() ? v : v * (u.factor() * 1e6);
    }

    private static String describe(JsonNode n) {
        return n == null ? "missing" : n.isArray() ? n.size() + " entries" : n.getNodeType().name().toLowerCase(java.util.Locale.ROOT);
    }

    private static InputException broken(String where, String what, String rule) {
        return new InputException(where + ": " + what + " (WCON rule: " + rule + ")");
    }

    private static boolean finite(double[] xy) {
        if (xy != null) {
            for (double v : xy) {
                if (!Double.isFinite(v)) {
                    return false;
                }
            }
        }
        return true;
    }

    private static boolean close(double a, double b) {
        return (Double.isNaN(a) && Double.isNaN(b)) || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.max(Math.abs(a), Math.abs(b)));
    }

    private static boolean allClose(double[] a, double[] b) {
        for (int i = 0; i < a.length; i++) {
            if (!close(a[i], b[i])) {
                return false;
            }
        }
        return true;
    }
}
