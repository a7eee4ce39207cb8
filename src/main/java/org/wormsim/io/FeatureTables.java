package org.wormsim.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FrameFeatures;
import org.wormsim.features.Stats;

/**
 * CSV tables of features (docs/FEATURES.md) that a statistics package reads directly: one header
 * row, comma separated, '.' decimals, an empty cell for a missing value, no comment lines.
 * <ul>
 * <li>per frame: {@code frame,t_s,status,<feature columns>};</li>
 * <li>per clip: {@code feature,kind,n,mean,sd,median,mean_abs}, one row per per-frame feature
 *     ({@code kind=frame}) then one per clip-level feature ({@code kind=clip}: its value in
 *     {@code mean} and {@code median}, n = 1 when known);</li>
 * <li>across clips, wide: {@code clip,unit,<clip-level features>,<feature>_mean,<feature>_sd…},
 *     one row per clip;</li>
 * <li>across clips, long: {@code feature,n_clips,mean,sd,median} of the per-clip values (clip
 *     means for per-frame features).</li>
 * </ul>
 */
public final class FeatureTables {
    private static final int DIGITS = 6;

    private FeatureTables() {
    }

    /** A clip's features and the name it is reported under. */
    public record Named(String clip, ClipFeatures features) {
    }

    public static void writeFrames(Path file, ClipFeatures f) throws IOException {
        AtomicFile.writeString(file, frames(f));
    }

    public static void writeSummary(Path file, ClipFeatures f) throws IOException {
        AtomicFile.writeString(file, summary(f));
    }

    public static void writeClips(Path file, List<Named> clips) throws IOException {
        AtomicFile.writeString(file, clips(clips));
    }

    public static void writeAcrossClips(Path file, List<Named> clips) throws IOException {
        AtomicFile.writeString(file, acrossClips(clips));
    }

    static String frames(ClipFeatures f) {
        StringBuilder b = new StringBuilder();
        b.append("frame,t_s,status");
        for (String c : f.columnNames()) {
            b.append(',').append(c);
        }
        b.append('\n');
        for (FrameFeatures fr : f.frames()) {
            b.append(fr.index()).append(',');
            cell(b, fr.timeS()).append(',').append(fr.status().token());
            for (double v : fr.values()) {
                cell(b.append(','), v);
            }
            b.append('\n');
        }
        return b.toString();
    }

    static String summary(ClipFeatures f) {
        StringBuilder b = new StringBuilder("feature,kind,n,mean,sd,median,mean_abs\n");
        for (Map.Entry<String, Stats> e : f.stats().entrySet()) {
            Stats s = e.getValue();
            b.append(e.getKey()).append(",frame,").append(s.n());
            cell(b.append(','), s.mean());
            cell(b.append(','), s.sd());
            cell(b.append(','), s.median());
            cell(b.append(','), s.meanAbs()).append('\n');
        }
        for (Map.Entry<String, Double> e : f.clipValues().entrySet()) {
            double v = e.getValue();
            b.append(e.getKey()).append(",clip,").append(Double.isFinite(v) ? 1 : 0);
            cell(b.append(','), v).append(',');
            cell(b.append(','), v).append(",\n");
        }
        return b.toString();
    }

    static String clips(List<Named> clips) {
        Map<String, List<Double>> cols = perClipValues(clips, true);
        StringBuilder b = new StringBuilder("clip,unit");
        for (String c : cols.keySet()) {
            b.append(',').append(c);
        }
        b.append('\n');
        for (int i = 0; i < clips.size(); i++) {
            b.append(csvText(clips.get(i).clip())).append(',').append(clips.get(i).features().unit().token());
            for (List<Double> v : cols.values()) {
                cell(b.append(','), v.get(i));
            }
            b.append('\n');
        }
        return b.toString();
    }

    static String acrossClips(List<Named> clips) {
        StringBuilder b = new StringBuilder("feature,n_clips,mean,sd,median\n");
        for (Map.Entry<String, List<Double>> e : perClipValues(clips, false).entrySet()) {
            Stats s = Stats.of(e.getValue().stream().mapToDouble(Double::doubleValue).toArray());
            b.append(e.getKey()).append(',').append(s.n());
            cell(b.append(','), s.mean());
            cell(b.append(','), s.sd());
            cell(b.append(','), s.median()).append('\n');
        }
        return b.toString();
    }

    /** Column → one value per clip (NaN where a clip lacks it): clip-level values, means (and sds). */
    private static Map<String, List<Double>> perClipValues(List<Named> clips, boolean withSd) {
        Set<String> names = new LinkedHashSet<>();
        List<Map<String, Double>> rows = new ArrayList<>();
        for (Named n : clips) {
            Map<String, Double> row = new LinkedHashMap<>(n.features().clipValues());
            for (Map.Entry<String, Stats> e : n.features().stats().entrySet()) {
                row.put(e.getKey() + "_mean", e.getValue().mean());
                if (withSd) {
                    row.put(e.getKey() + "_sd", e.getValue().sd());
                }
            }
            names.addAll(row.keySet());
            rows.add(row);
        }
        Map<String, List<Double>> out = new LinkedHashMap<>();
        for (String name : names) {
            List<Double> v = new ArrayList<>();
            for (Map<String, Double> row : rows) {
                v.add(row.getOrDefault(name, Double.NaN));
            }
            out.put(name, v);
        }
        return out;
    }

    private static StringBuilder cell(StringBuilder b, double v) {
        return Double.isFinite(v) ? Decimal.append(b, v, DIGITS) : b;
    }

    /** A text cell, quoted when it holds a comma, quote or newline (RFC 4180). */
    static String csvText(String s) {
        return s.matches(".*[,\"\\n\\r].*") ? '"' + s.replace("\"", "\"\"") + '"' : s;
    }
}
