package org.wormsim.analyzer;

import org.wormsim.model.ConfigException;
import org.wormsim.skeleton.Spine;

/**
 * Extends a pruned centre line to the tips of the body. Thinning removes border pixels until one
 * pixel is left, so at a blunt end it stops about one body half-width short of the tip. For each
 * end of the path this stage fits a straight line (principal axis of the points, least squares)
 * to the last {@code fitHalfWidths} half-widths of the path, oriented outward, and walks from the
 * end point along it in steps of {@value #STEP} px until the sample leaves the mask (or
 * {@code maxHalfWidths} half-widths are walked). The tip is put midway between the last sample
 * inside and the first outside, i.e. on the mask's boundary to within {@value #STEP} / 2 px, and
 * points are appended about 1 px apart between the old end and the tip (sub-pixel coordinates).
 * The half-width is the mask's area divided by twice the path's length.
 */
public final class EndExtension {
    /** Walking step along the end direction, px. */
    static final double STEP = 0.25;
    private final Settings settings;

    /**
     * @param enabled whether to extend at all
     * @param fitHalfWidths the end direction is fitted over this many half-widths of path, &gt; 0
     * @param maxHalfWidths an end is extended by at most this many half-widths, &gt; 0
     */
    public record Settings(boolean enabled, double fitHalfWidths, double maxHalfWidths) {
        public Settings {
            if (!(fitHalfWidths > 0 && fitHalfWidths <= 10)) {
                throw new ConfigException("fitHalfWidths", "must be in (0, 10], got " + fitHalfWidths);
            }
            if (!(maxHalfWidths > 0 && maxHalfWidths <= 10)) {
                throw new ConfigException("maxHalfWidths", "must be in (0, 10], got " + maxHalfWidths);
            }
        }
    }

    public EndExtension(Settings settings) {
        this.settings = settings;
    }

    /**
     * @param path the pruned centre line, pixel centres in {@code mask}'s coordinates
     * @param mask the filled worm mask the path lies in
     * @return the path with both ends extended to the mask's boundary (the same path when disabled
     *     or when it has fewer than two points)
     */
    public Spine apply(Spine path, BinaryImage mask) {
        if (!settings.enabled() || path.size() < 2 || !(path.length() > 0)) {
            return path;
        }
        double halfWidth = mask.count() / (2 * path.length());
        double fit = Math.max(2, settings.fitHalfWidths() * halfWidth);
        double max = settings.maxHalfWidths() * halfWidth;
        double[] head = extension(path.reversed(), mask, fit, max);
        double[] tail = extension(path, mask, fit, max);
        double[] body = path.toArray();
        double[] out = new double[head.length + body.length + tail.length];
        for (int i = 0; i < head.length; i += 2) {
            // head extension was built outward; it goes in front, tip first
            out[head.length - 2 - i] = head[i];
            out[head.length - 1 - i] = head[i + 1];
        }
        System.arraycopy(body, 0, out, head.length, body.length);
        System.arraycopy(tail, 0, out, head.length + body.length, tail.length);
        return Spine.of(out);
    }

    /** Points beyond the last point of {@code p}, outward, ending at the tip; empty when none. */
    private static double[] extension(Spine p, BinaryImage mask, double fit, double max) {
        int n = p.size();
        double ex = p.x(n - 1);
        double ey = p.y(n - 1);
        // points within arc length `fit` of the end
        int first = n - 1;
        double s = 0;
        while (first > 0 && s < fit) {
            s += Math.hypot(p.x(first) - p.x(first - 1), p.y(first) - p.y(first - 1));
            first--;
        }
        double[] d = axis(p, first, n - 1);
        if (d == null) {
            return new double[0];
        }
        double last = 0;
        for (double t = STEP; t <= max; t += STEP) {
            if (!mask.get((int) Math.round(ex + t * d[0]), (int) Math.round(ey + t * d[1]))) {
                break;
            }
            last = t;
        }
        if (last == 0) {
            return new double[0];
        }
        double tip = Math.min(max, last + STEP / 2);
        int k = (int) Math.ceil(tip - 1e-9);
        double[] out = new double[2 * k];
        for (int i = 1; i <= k; i++) {
            double t = i == k ? tip : i;
            out[2 * (i - 1)] = ex + t * d[0];
            out[2 * (i - 1) + 1] = ey + t * d[1];
        }
        return out;
    }

    /** Unit principal axis of points a … b of {@code p}, pointing from a toward b; null if degenerate. */
    private static double[] axis(Spine p, int a, int b) {
        int m = b - a + 1;
        double mx = 0;
        double my = 0;
        for (int i = a; i <= b; i++) {
            mx += p.x(i) / m;
            my += p.y(i) / m;
        }
        double sxx = 0;
        double syy = 0;
        double sxy = 0;
        for (int i = a; i <= b; i++) {
            double dx = p.x(i) - mx;
            double dy = p.y(i) - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        double theta = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double ux = Math.cos(theta);
        double uy = Math.sin(theta);
        double ox = p.x(b) - p.x(a);
        double oy = p.y(b) - p.y(a);
        double dot = ux * ox + uy * oy;
        if (Math.hypot(ox, oy) == 0) {
            return null;
        }
        return dot < 0 ? new double[] {-ux, -uy} : new double[] {ux, uy};
    }
}
