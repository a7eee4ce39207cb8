package org.wormsim.analyzer;

import org.wormsim.skeleton.Spine;

/**
 * Moves a pruned centre line from pixel centres onto the body's middle, to sub-pixel precision
 * (written here: OpenCV has no such step). A thinned line is a chain of whole pixels, up to half a
 * pixel off the true centre and staircased; its direction at the short segments near the head
 * (Table 1's first segments are a few pixels long) then jitters by several degrees. Each point is
 * moved to the midpoint of the chord across the body through it, perpendicular to the line's local
 * direction (the principal axis of the path within ±h, h the median half-width along the path),
 * the chord's ends being the body's two edges ({@link WormPatch#chord}); done twice, the second
 * time with directions measured on the line the first pass centred. Across a
 * circular bend that chord runs through the centre of curvature, so its midpoint lies on the axis
 * whatever the curvature. A point whose chord is shorter than h or longer than 2.6 h (it crossed
 * into another part of the body, or left it) stays where it is. Bodies at most
 * {@value EndExtension#NARROW_PX} px wide are left alone: their chords are too short to beat the
 * pixel grid.
 */
public final class ChordCentring {
    /** Passes: the second measures directions on the line the first centred, free of the staircase. */
    static final int PASSES = 2;

    /** The centred path; the same path for narrow bodies or paths of fewer than three points. */
    public Spine apply(Spine path, WormPatch patch) {
        double h = EndExtension.medianHalfWidth(path, patch);
        if (2 * h <= EndExtension.NARROW_PX || path.size() < 3) {
            return path;
        }
        Spine p = path;
        for (int pass = 0; pass < PASSES; pass++) {
            p = pass(p, patch, h);
        }
        return p;
    }

    private static Spine pass(Spine path, WormPatch patch, double h) {
        int n = path.size();
        double[] out = path.toArray();
        double[] seg = new double[n];
        for (int k = 1; k < n; k++) {
            seg[k] = EndExtension.seg(path, k);
        }
        Sums sums = new Sums(path);
        int a = 0;
        int b = 0;
        double sa = 0;
        double sb = 0;
        for (int i = 0; i < n; i++) {
            if (i > 0) {
                sa += seg[i];
                sb -= seg[i];
            }
            while (a < i && sa - seg[a + 1] >= h) {
                sa -= seg[a + 1];
                a++;
            }
            while (b < n - 1 && sb < h) {
                b++;
                sb += seg[b];
            }
            double[] u = sums.axis(a, b, path);
            if (u == null) {
                continue;
            }
            double[] c = patch.chord(path.x(i), path.y(i), -u[1], u[0], 2 * h + 2);
            if (c != null && c[2] >= h && c[2] <= 2.6 * h) {
                out[2 * i] = c[0];
                out[2 * i + 1] = c[1];
            }
        }
        return Spine.of(out);
    }

    /**
     * Prefix sums of the path's coordinates, their squares and products (relative to its first
     * point), so that the principal axis of any run of points costs the same whatever its length.
     */
    private static final class Sums {
        private final double[] x;
        private final double[] y;
        private final double[] xx;
        private final double[] yy;
        private final double[] xy;

        Sums(Spine p) {
            int n = p.size();
            x = new double[n + 1];
            y = new double[n + 1];
            xx = new double[n + 1];
            yy = new double[n + 1];
            xy = new double[n + 1];
            double x0 = p.x(0);
            double y0 = p.y(0);
            for (int k = 0; k < n; k++) {
                double dx = p.x(k) - x0;
                double dy = p.y(k) - y0;
                x[k + 1] = x[k] + dx;
                y[k + 1] = y[k] + dy;
                xx[k + 1] = xx[k] + dx * dx;
                yy[k + 1] = yy[k] + dy * dy;
                xy[k + 1] = xy[k] + dx * dy;
            }
        }

        /** {@link EndExtension#axis} of points a … b. */
        double[] axis(int a, int b, Spine p) {
            int m = b - a + 1;
            double sx = x[b + 1] - x[a];
            double sy = y[b + 1] - y[a];
            double sxx = xx[b + 1] - xx[a] - sx * sx / m;
            double syy = yy[b + 1] - yy[a] - sy * sy / m;
            double sxy = xy[b + 1] - xy[a] - sx * sy / m;
            return EndExtension.principal(sxx, syy, sxy, p.x(b) - p.x(a), p.y(b) - p.y(a));
        }
    }
}
