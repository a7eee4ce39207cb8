package org.wormsim.features;

import org.wormsim.skeleton.Spine;

/**
 * The shape of one skeleton (points P0 = head … PN = tail), computed without reference to other
 * frames. For the centroid the polyline is treated as a uniform line (mass per unit arc length),
 * so it does not depend on how the points are spaced along it (Table 1 or uniform); bend angles
 * do, since each spans two segments:
 * <ul>
 * <li>length L = Σ|P_{k+1} − P_k|;</li>
 * <li>centroid c = Σ l_k m_k / L, with l_k and m_k the length and midpoint of segment k
 *     (d_k = P_{k+1} − P_k is segment k);</li>
 * <li>principal axis u: the direction of the narrowest strip (two parallel lines) that encloses
 *     all points ({@link NarrowestStrip}), oriented toward the head, so that the mean of the
 *     anterior half of the points minus that of the posterior half has a positive component
 *     along u. (The second-moment axis is not used: it tilts when the body holds a non-whole
 *     number of waves, which inflated the amplitude of a 1.67-wave sine by 5.6 %.);</li>
 * <li>amplitude A = w / L · 100 %, w the width of that strip, i.e. the width of the skeleton
 *     across its principal axis, max_k n·P_k − min_k n·P_k with n ⟂ u, as a percentage of its
 *     length;</li>
 * <li>bend angle at interior point k (1 … N−1) = atan2(d_{k−1} × d_k, d_{k−1} · d_k): the signed
 *     turning angle from segment k−1 to segment k, in (−π, π]; positive is a counter-clockwise turn
 *     in the coordinate frame of the file (in image coordinates, y down, that looks clockwise).</li>
 * </ul>
 * A skeleton of zero length has NaN for everything.
 */
public record Posture(double length, double cx, double cy, double ux, double uy, double amplitudePercent,
        double[] bendRad) {
    public Posture {
        bendRad = bendRad.clone();
    }

    @Override
    public double[] bendRad() {
        return bendRad.clone();
    }

    /** Bend angle at interior point {@code k} (1 … N−1), rad. */
    public double bend(int k) {
        return bendRad[k - 1];
    }

    /** The posture of {@code s}, which needs at least 2 points. */
    public static Posture of(Spine s) {
        int n = s.size();
        double len = 0;
        double sx = 0;
        double sy = 0;
        for (int k = 0; k + 1 < n; k++) {
            double l = Math.hypot(s.x(k + 1) - s.x(k), s.y(k + 1) - s.y(k));
            len += l;
            sx += l * 0.5 * (s.x(k) + s.x(k + 1));
            sy += l * 0.5 * (s.y(k) + s.y(k + 1));
        }
        double[] bends = new double[Math.max(0, n - 2)];
        if (!(len > 0)) {
            java.util.Arrays.fill(bends, Double.NaN);
            return new Posture(Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, bends);
        }
        double cx = sx / len;
        double cy = sy / len;
        double[] px = new double[n];
        double[] py = new double[n];
        for (int k = 0; k < n; k++) {
            px[k] = s.x(k);
            py[k] = s.y(k);
        }
        NarrowestStrip.Result strip = NarrowestStrip.of(px, py);
        double ux = strip.ux();
        double uy = strip.uy();
        double[] front = halfCentroid(s, 0, n / 2);
        double[] back = halfCentroid(s, n - n / 2, n);
        if ((front[0] - back[0]) * ux + (front[1] - back[1]) * uy < 0) {
            ux = -ux;
            uy = -uy;
        }
        for (int k = 1; k + 1 < n; k++) {
            double ax = s.x(k) - s.x(k - 1);
            double ay = s.y(k) - s.y(k - 1);
            double bx = s.x(k + 1) - s.x(k);
            double by = s.y(k + 1) - s.y(k);
            boolean degenerate = (ax == 0 && ay == 0) || (bx == 0 && by == 0);
            bends[k - 1] = degenerate ? Double.NaN : Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
        }
        return new Posture(len, cx, cy, ux, uy, 100 * strip.width() / len, bends);
    }

    private static double[] halfCentroid(Spine s, int from, int to) {
        double x = 0;
        double y = 0;
        for (int k = from; k < to; k++) {
            x += s.x(k);
            y += s.y(k);
        }
        return new double[] {x / (to - from), y / (to - from)};
    }
}
