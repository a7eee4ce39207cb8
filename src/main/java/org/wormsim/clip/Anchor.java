package org.wormsim.clip;

import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.skeleton.Spine;

/**
 * A pose a fit starts from, or the line of the frame a clean path is checked against: its N+1
 * nodes {x_0, y_0, …} (full-frame px), its silhouette's centroid, and the slide along its track
 * expected of the next frame, px ({@link TrackSlide}). Written here: arc-length resampling and the
 * comparison of two lines' ends.
 */
record Anchor(double[] nodes, double[] centroid, double slidePx) {
    /** The clean frame {@code a}'s line {@code path} as {@code n}+1 evenly spaced nodes; {@code roi} places its box. */
    static Anchor of(Spine path, FrameAnalysis a, Box roi, int n) {
        return new Anchor(resampled(path, n), centroid(a, roi), 0);
    }

    /** This pose with its nodes in the other order. */
    Anchor reversed() {
        return new Anchor(Continuity.reversed(nodes), centroid, slidePx);
    }

    /**
     * How far the ends of {@code next}'s line lie from this line's, moved by the shift of the
     * silhouette's centroid, px: the larger of the two ends' distances, in the end order that
     * makes it smaller (a clean path's end order is arbitrary). A worm's end moves a few percent
     * of its length between frames; a clean path whose end jumps much farther has lost the end
     * (a hooked head taken for part of the body, a path cut short across a touching head).
     */
    double endJumpPx(Anchor next) {
        double dx = next.centroid[0] - centroid[0];
        double dy = next.centroid[1] - centroid[1];
        double[] b = next.nodes;
        int l = nodes.length - 2;
        double same = Math.max(Math.hypot(nodes[0] + dx - b[0], nodes[1] + dy - b[1]),
                Math.hypot(nodes[l] + dx - b[l], nodes[l + 1] + dy - b[l + 1]));
        double turned = Math.max(Math.hypot(nodes[0] + dx - b[l], nodes[1] + dy - b[l + 1]),
                Math.hypot(nodes[l] + dx - b[0], nodes[l + 1] + dy - b[1]));
        return Math.min(same, turned);
    }

    /** Centroid of the frame's silhouette, full-frame px; {@code roi} places its box. */
    static double[] centroid(FrameAnalysis a, Box roi) {
        BinaryImage m = a.mask();
        double sx = 0;
        double sy = 0;
        int count = 0;
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (m.get(x, y)) {
                    sx += x;
                    sy += y;
                    count++;
                }
            }
        }
        count = Math.max(1, count);
        return new double[] {roi.x() + a.maskBox().x() + sx / count, roi.y() + a.maskBox().y() + sy / count};
    }

    /**
     * {@code count}+1 points evenly spaced in arc length along {@code path}: {x_0, y_0, …}; all at
     * the first point when the path has no length. ({@code Segmentation.cut} does the same, with
     * the arc positions rounded differently; the fit's start is kept bit for bit as it was.)
     */
    static double[] resampled(Spine path, int count) {
        double[] arc = new double[path.size()];
        for (int i = 1; i < path.size(); i++) {
            arc[i] = arc[i - 1] + Math.hypot(path.x(i) - path.x(i - 1), path.y(i) - path.y(i - 1));
        }
        double[] xy = new double[2 * (count + 1)];
        int j = 1;
        for (int k = 0; k <= count; k++) {
            double s = arc[arc.length - 1] * k / count;
            while (j < arc.length - 1 && arc[j] < s) {
                j++;
            }
            double seg = arc[j] - arc[j - 1];
            double t = seg > 0 ? Math.max(0, Math.min(1, (s - arc[j - 1]) / seg)) : 0;
            xy[2 * k] = path.x(j - 1) + t * (path.x(j) - path.x(j - 1));
            xy[2 * k + 1] = path.y(j - 1) + t * (path.y(j) - path.y(j - 1));
        }
        return xy;
    }
}
