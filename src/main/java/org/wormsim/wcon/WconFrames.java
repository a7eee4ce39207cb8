package org.wormsim.wcon;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * One WCON worm's time points as a skeleton series. A worm with centre lines (two or more points
 * per time, one count throughout) is a skeleton series, head first ({@code head: "R"} reversed;
 * "?" refused); its times with only a single point or a centroid become {@code centroid_only}
 * frames. A worm with only single points or centroids is a one-point series (the centroid where
 * given, else the point). Frames sit at index round((t − t₀)·fps), fps the file's or 1 / the
 * median time step, and indices no time fills are {@code no_worm} frames, so gaps stay gaps (with
 * consecutive indices instead when two times would share one). Our own files give their frame
 * indices, the statuses of frames without a centre line and, where any is not ok (coiled), those
 * of the frames with one in {@code @wormsim}, and are rebuilt from them exactly.
 */
final class WconFrames {
    private record Row(double t, FrameStatus status, Spine spine) {
    }

    private WconFrames() {
    }

    static SkeletonSeries series(WconRecords.Worm w, boolean pixels, double fileFps, String segmentation,
            Map<String, String> provenance, JsonNode ours) {
        List<WconRecords.Point> pts = w.points();
        int points = 0;
        boolean single = false;
        for (WconRecords.Point p : pts) {
            int n = p.xy() == null ? 0 : p.xy().length / 2;
            if (n >= 2 && p.head().equals("?")) {
                throw new IllegalArgumentException(p.where() + ": head unknown (\"?\", e.g. the analyzer's paths): "
                        + "tag and skeletonize the centre-line file first");
            }
            if (n >= 2 && points == 0) {
                points = n;
            } else if (n >= 2 && n != points) {
                throw new IllegalArgumentException(p.where() + " has " + n + " points, earlier times " + points
                        + ": one point count per worm is supported");
            }
            single |= n == 1 || (n == 0 && Double.isFinite(p.cx()) && Double.isFinite(p.cy()));
        }
        if (points == 0 && !single) {
            throw new IllegalArgumentException("no positions at any time");
        }
        List<Row> rows = new ArrayList<>(pts.size());
        for (WconRecords.Point p : pts) {
            rows.add(row(p, points));
        }
        double fps = fileFps > 0 ? fileFps : 1 / medianStep(rows);
        String seg = points == 0 ? "centroid" : segmentation;
        List<SkeletonFrame> frames = ownFrames(w, rows, ours);
        if (frames == null) {
            frames = frames(rows, fps);
        }
        return new SkeletonSeries(pixels ? LengthUnit.PX : LengthUnit.UM, Math.max(1, points), fps, seg, provenance,
                frames);
    }

    private static Row row(WconRecords.Point p, int points) {
        double[] xy = p.xy();
        boolean centroid = Double.isFinite(p.cx()) && Double.isFinite(p.cy());
        if (points == 0) {
            return centroid || xy != null
                    ? new Row(p.timeS(), FrameStatus.OK, Spine.of(centroid ? new double[] {p.cx(), p.cy()} : xy))
                    : new Row(p.timeS(), FrameStatus.NO_WORM, null);
        }
        if (xy != null && xy.length >= 4) {
            Spine s = Spine.of(xy);
            return new Row(p.timeS(), FrameStatus.OK, p.head().equals("R") ? s.reversed() : s);
        }
        return new Row(p.timeS(), xy != null || centroid ? FrameStatus.CENTROID_ONLY : FrameStatus.NO_WORM, null);
    }

    /**
     * Frames as wormsim wrote them: the record's {@code @wormsim.frame} indices (and
     * {@code @wormsim.status}, when given, the statuses of those with a centre line) for its times,
     * and {@code @wormsim.frames_without_centre_line} for the rest (the record's own, in a file of
     * several worms, else the file's); null when the file does not say.
     */
    private static List<SkeletonFrame> ownFrames(WconRecords.Worm w, List<Row> rows, JsonNode ours) {
        if (ours == null || w.customFields().size() != 1) {
            return null;
        }
        JsonNode recOurs = w.customFields().get(0).path(WconReader.OURS);
        JsonNode idx = recOurs.path("frame");
        JsonNode rest = recOurs.has("frames_without_centre_line") ? recOurs.path("frames_without_centre_line")
                : ours.path("frames_without_centre_line");
        if (!idx.isArray() || idx.size() != rows.size() || !rest.path("frame").isArray()) {
            return null;
        }
        JsonNode st = w.customFields().get(0).path(WconReader.OURS).path("status");
        if (!st.isMissingNode() && !(st.isArray() && st.size() == rows.size())) {
            throw new IllegalArgumentException("@wormsim.status must be an array of " + rows.size()
                    + " statuses, one per time");
        }
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            Row r = rows.get(i);
            FrameStatus status = r.spine() != null && st.isArray() ? FrameStatus.fromToken(st.get(i).asText()) : r.status();
            frames.add(new SkeletonFrame(idx.get(i).asInt(), r.t(), status, r.spine()));
        }
        JsonNode f = rest.path("frame");
        for (int i = 0; i < f.size(); i++) {
            frames.add(new SkeletonFrame(f.get(i).asInt(), rest.path("t").path(i).asDouble(),
                    FrameStatus.fromToken(rest.path("status").path(i).asText()), null));
        }
        frames.sort(Comparator.comparingInt(SkeletonFrame::index));
        for (int i = 1; i < frames.size(); i++) {
            if (frames.get(i).index() == frames.get(i - 1).index()) {
                throw new IllegalArgumentException("@wormsim: frame " + frames.get(i).index() + " appears twice");
            }
        }
        return frames;
    }

    private static List<SkeletonFrame> frames(List<Row> rows, double fps) {
        double t0 = rows.get(0).t();
        long[] idx = new long[rows.size()];
        boolean regular = true;
        for (int i = 0; i < rows.size(); i++) {
            idx[i] = Math.round((rows.get(i).t() - t0) * fps);
            regular &= i == 0 || idx[i] > idx[i - 1];
        }
        regular &= idx[idx.length - 1] < 10L * rows.size() + 1000;
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            Row r = rows.get(i);
            if (regular) {
                while (frames.size() < idx[i]) {
                    frames.add(new SkeletonFrame(frames.size(), t0 + frames.size() / fps, FrameStatus.NO_WORM, null));
                }
            }
            frames.add(new SkeletonFrame(frames.size(), r.t(), r.status(), r.spine()));
        }
        return frames;
    }

    private static double medianStep(List<Row> rows) {
        double[] d = new double[Math.max(0, rows.size() - 1)];
        for (int i = 1; i < rows.size(); i++) {
            d[i - 1] = rows.get(i).t() - rows.get(i - 1).t();
        }
        if (d.length == 0) {
            return 1;
        }
        Arrays.sort(d);
        return d[d.length / 2] > 0 ? d[d.length / 2] : 1;
    }
}
