package org.wormsim.analyzer;

import org.hipparchus.linear.Array2DRowRealMatrix;
import org.hipparchus.linear.ArrayRealVector;
import org.hipparchus.linear.RealMatrix;
import org.hipparchus.linear.RealVector;
import org.hipparchus.optim.nonlinear.vector.leastsquares.MultivariateJacobianFunction;
import org.hipparchus.util.Pair;

/**
 * The least-squares model of a worm's pose against one frame's silhouette, for {@link PoseFit}: a
 * chain of N equal segments of length ds, anchored at its middle node c = N/2, with parameters
 * P = (x_c, y_c, Θ_c, ds, φ_1 … φ_{N−1}) (the middle node, the direction of segment c, the segment
 * length, the turn at each inner node), and its residuals with their analytic Jacobian:
 * <ol>
 *   <li><b>medial</b>, at every node and segment midpoint q at arc fraction s: S(q) − h(s), S the
 *       silhouette's signed distance (bilinear; positive inside) and h the worm's half-width there:
 *       zero on the body's centre line, where the distance to the background is the half-width.
 *       Where the body lies on itself S exceeds h; the excess is weighted by {@value #EXCESS}, at
 *       the tips too (a head lying on the body is inside the silhouette); a tip short of its
 *       half-width, sticking out, by {@value #TIP};</li>
 *   <li><b>coverage</b>, at sampled worm pixels p: max(0, |p − n(p)| − h − 1), n(p) the nearest
 *       point of the chain: a worm pixel the drawn body leaves out;</li>
 *   <li><b>smoothness</b>, ds·(φ_{k+1} − φ_k): the change of curvature along the body;</li>
 *   <li><b>prior</b>, ds·(φ_k − φ⁰_k) against the pose the fit started from (the neighbouring
 *       frame's): the change of curvature in time;</li>
 *   <li><b>length</b>, N·ds − L against the worm's length.</li>
 * </ol>
 * The node derivatives are those of a rotation about the node a parameter turns: ∂p_i/∂Θ_c =
 * R(p_i − p_c), ∂p_i/∂φ_m = R(p_i − p_m) for i &gt; m &gt; c and −R(p_i − p_m) for i &lt; m ≤ c,
 * R the quarter turn (x, y) → (−y, x). The Jacobian is exact except in two places, where it holds
 * a quantity fixed within a step, as ICP holds its correspondences: a coverage row's half-width h
 * at the nearest point (its arc position moves with the chain), and the factor ds of the
 * smoothness and prior rows. Measured on 2026-12-24, the exact derivatives let the chain slide
 * round a coil so that its wider parts cover more pixels: the Broekmans clip's coiled frames then
 * followed the kymogram at r = 0.57 instead of 0.82 (RealFootageTest). The optimiser reads the
 * rows reduced to n+4 ({@link TriangularRows}), which gives it the same steps with its QR
 * decomposition on 28 rows instead of about 250 (N = 24, 150 coverage samples). Written here
 * because no library models a chain against a distance map; the optimiser (Levenberg–Marquardt)
 * is Hipparchus'.
 */
final class PoseModel implements MultivariateJacobianFunction {
    /** Weight of the signed distance's excess over the half-width (a body lying on itself). */
    static final double EXCESS = 0.3;
    /** Weight of a tip's signed distance short of its half-width: a tip does not stick out of the body (inside it, where the body lies on itself, it weighs {@link #EXCESS}). */
    static final double TIP = 3;
    /** Slack on the nearest-segment search's skip test, px (far above the rounding of pixel distances). */
    private static final double NEAREST_MARGIN_PX = 1e-6;

    private final int n;
    private final int c;
    private final float[] sdf;
    private final int w;
    private final int h;
    private final double[] halfWidth;
    private final double[] coverX;
    private final double[] coverY;
    private final double coverWeight;
    private final double[] priorTurn;
    private final double lengthPx;
    private final Weights weights;

    /** Weights of the smoothness, prior and length residuals against the image terms (px). */
    record Weights(double smooth, double prior, double length) {
    }

    /**
     * @param segments N
     * @param sdf signed distance map of the silhouette, row-major {@code w × h}, px
     * @param halfWidth the worm's half-width at N+1 evenly spaced arc fractions, px
     * @param coverX x of the sampled worm pixels (map coordinates)
     * @param coverY y likewise
     * @param start the start pose's parameters (its turns φ⁰ are the prior)
     * @param lengthPx the worm's length L
     */
    PoseModel(int segments, float[] sdf, int w, int h, double[] halfWidth, double[] coverX, double[] coverY,
            double[] start, double lengthPx, Weights weights) {
        this.n = segments;
        this.c = segments / 2;
        this.sdf = sdf;
        this.w = w;
        this.h = h;
        this.halfWidth = halfWidth;
        this.coverX = coverX;
        this.coverY = coverY;
        this.priorTurn = turns(segments, start);
        this.lengthPx = lengthPx;
        this.weights = weights;
        this.coverWeight = coverX.length == 0 ? 0 : 2 * Math.sqrt((2.0 * n + 1) / coverX.length);
    }

    /** Rows of {@link #value}: the reduced system's, n+4. */
    int residualCount() {
        return n + 4;
    }

    /** Rows of {@link #full}: every residual. */
    int rowCount() {
        return 2 * n + 1 + coverX.length + (n - 2) + (n - 1) + 1;
    }

    /** The nodes of parameters {@code p}: {x_0, y_0, …, x_N, y_N}. */
    static double[] nodes(int n, double[] p) {
        int c = n / 2;
        double[] xy = new double[2 * (n + 1)];
        xy[2 * c] = p[0];
        xy[2 * c + 1] = p[1];
        double ds = p[3];
        double theta = p[2];
        for (int k = c; k < n; k++) {
            if (k > c) {
                theta += p[3 + k];
            }
            xy[2 * (k + 1)] = xy[2 * k] + ds * Math.cos(theta);
            xy[2 * (k + 1) + 1] = xy[2 * k + 1] + ds * Math.sin(theta);
        }
        theta = p[2];
        for (int k = c - 1; k >= 0; k--) {
            theta -= p[4 + k];
            xy[2 * k] = xy[2 * (k + 1)] - ds * Math.cos(theta);
            xy[2 * k + 1] = xy[2 * (k + 1) + 1] - ds * Math.sin(theta);
        }
        return xy;
    }

    /** Parameters of the chain through {@code nodes} (N+1 points, evenly spaced or nearly). */
    static double[] parameters(int n, double[] nodes) {
        int c = n / 2;
        double[] p = new double[n + 3];
        p[0] = nodes[2 * c];
        p[1] = nodes[2 * c + 1];
        double len = 0;
        double[] dir = new double[n];
        for (int k = 0; k < n; k++) {
            double dx = nodes[2 * k + 2] - nodes[2 * k];
            double dy = nodes[2 * k + 3] - nodes[2 * k + 1];
            len += Math.hypot(dx, dy);
            dir[k] = Math.atan2(dy, dx);
        }
        p[2] = dir[c];
        p[3] = len / n;
        for (int k = 1; k < n; k++) {
            p[3 + k] = Math.IEEEremainder(dir[k] - dir[k - 1], 2 * Math.PI);
        }
        return p;
    }

    /** The turns φ_0 … φ_N of parameters {@code p} (φ_0 = φ_N = 0). */
    static double[] turns(int n, double[] p) {
        double[] t = new double[n + 1];
        System.arraycopy(p, 4, t, 1, n - 1);
        return t;
    }

    /** A sink for the model's residual rows: each row's Jacobian (read, not kept) and its residual. */
    @FunctionalInterface
    interface Rows {
        void add(double[] jacobianRow, double residual);
    }

    /**
     * The residuals at {@code point} reduced to n+4 rows with their Jacobian ({@link
     * TriangularRows}): the same sum of squares and linear model as {@link #full}'s rows, at a
     * fraction of the optimiser's cost.
     */
    @Override
    public Pair<RealVector, RealMatrix> value(RealVector point) {
        TriangularRows t = new TriangularRows(n + 3);
        rows(point.toArray(), t::add);
        return new Pair<>(new ArrayRealVector(t.residuals(), false), new Array2DRowRealMatrix(t.jacobian(), false));
    }

    /** Every residual at {@code point}, in the order the class javadoc lists them, with its Jacobian. */
    Pair<RealVector, RealMatrix> full(RealVector point) {
        double[] r = new double[rowCount()];
        double[][] jac = new double[rowCount()][];
        int[] row = {0};
        rows(point.toArray(), (j, v) -> {
            jac[row[0]] = j.clone();
            r[row[0]++] = v;
        });
        return new Pair<>(new ArrayRealVector(r, false), new Array2DRowRealMatrix(jac, false));
    }

    /** Emits the residual rows at parameters {@code p}, in the order the class javadoc lists them. */
    private void rows(double[] p, Rows out) {
        double[] xy = nodes(n, p);
        int np = n + 3;
        double[] jac = new double[np];
        double[] zeros = new double[np];
        double ds = p[3];
        for (int q = 0; q <= 2 * n; q++) {
            int a = q / 2;
            int b = Math.min(n, a + 1);
            double t = (q % 2) * 0.5;
            double x = xy[2 * a] + t * (xy[2 * b] - xy[2 * a]);
            double y = xy[2 * a + 1] + t * (xy[2 * b + 1] - xy[2 * a + 1]);
            double[] s = sample(x, y);
            double target = halfWidthAt(q / (2.0 * n));
            double e = s[0] - target;
            boolean tip = q == 0 || q == 2 * n;
            double wt = e > 0 ? EXCESS : tip ? TIP : 1;
            java.util.Arrays.fill(jac, 0);
            pointJacobian(xy, p, a, b, t, wt * s[1], wt * s[2], jac);
            out.add(jac, wt * e);
        }
        double[] mid = midpoints(n, xy);
        double reachPad = reachPad(n, xy);
        double[] near = new double[2];
        int guess = 0;
        for (int j = 0; j < coverX.length; j++) {
            int bestSeg = nearest(n, xy, mid, reachPad, coverX[j], coverY[j], guess, near);
            double best = near[0];
            double bestT = near[1];
            guess = bestSeg;
            double d = Math.sqrt(best);
            double e = d - halfWidthAt((bestSeg + bestT) / n) - 1;
            if (e > 0 && d > 0) {
                java.util.Arrays.fill(jac, 0);
                double nx = xy[2 * bestSeg] + bestT * (xy[2 * bestSeg + 2] - xy[2 * bestSeg]);
                double ny = xy[2 * bestSeg + 1] + bestT * (xy[2 * bestSeg + 3] - xy[2 * bestSeg + 1]);
                double gx = -(coverX[j] - nx) / d * coverWeight;
                double gy = -(coverY[j] - ny) / d * coverWeight;
                pointJacobian(xy, p, bestSeg, bestSeg + 1, bestT, gx, gy, jac);
                out.add(jac, coverWeight * e);
            } else {
                out.add(zeros, 0);
            }
        }
        double ws = weights.smooth() * ds;
        for (int k = 1; k < n - 1; k++) {
            java.util.Arrays.fill(jac, 0);
            jac[4 + k] = ws;
            jac[3 + k] = -ws;
            out.add(jac, ws * (p[4 + k] - p[3 + k]));
        }
        double wp = weights.prior() * ds;
        for (int k = 1; k < n; k++) {
            java.util.Arrays.fill(jac, 0);
            jac[3 + k] = wp;
            out.add(jac, wp * (p[3 + k] - priorTurn[k]));
        }
        java.util.Arrays.fill(jac, 0);
        jac[3] = weights.length() * n;
        out.add(jac, weights.length() * (n * ds - lengthPx));
    }

    /** Midpoints of the chain's n segments, {x, y, …}. */
    static double[] midpoints(int n, double[] xy) {
        double[] mid = new double[2 * n];
        for (int k = 0; k < n; k++) {
            mid[2 * k] = 0.5 * (xy[2 * k] + xy[2 * k + 2]);
            mid[2 * k + 1] = 0.5 * (xy[2 * k + 1] + xy[2 * k + 3]);
        }
        return mid;
    }

    /** Half the chain's longest segment plus {@value #NEAREST_MARGIN_PX} px: how far a segment's points lie from its midpoint at most. */
    static double reachPad(int n, double[] xy) {
        double longest = 0;
        for (int k = 0; k < n; k++) {
            longest = Math.max(longest, Math.hypot(xy[2 * k + 2] - xy[2 * k], xy[2 * k + 3] - xy[2 * k + 1]));
        }
        return 0.5 * longest + NEAREST_MARGIN_PX;
    }

    /**
     * The segment of the chain {@code xy} (n segments) nearest (px, py): the least squared distance
     * and, among segments at that distance, the first, as a plain search over all of them finds
     * it; {@code out} receives the squared distance and the segment's parameter t of the nearest
     * point. The search starts at segment {@code guess} (the previous sample's, usually near) and
     * skips a segment whose midpoint ({@code mid}) lies farther than the best distance so far plus
     * {@code reachPad}: none of its points can be nearer.
     */
    static int nearest(int n, double[] xy, double[] mid, double reachPad, double px, double py, int guess, double[] out) {
        segmentDistance(xy, guess, px, py, out);
        double best = out[0];
        int bestSeg = guess;
        double bestT = out[1];
        if (!Double.isFinite(best)) {
            best = Double.MAX_VALUE;
            bestSeg = 0;
            bestT = 0;
        }
        double reach = Math.sqrt(best) + reachPad;
        double reach2 = reach * reach;
        for (int k = 0; k < n; k++) {
            double mx = px - mid[2 * k];
            double my = py - mid[2 * k + 1];
            if (k == guess && bestSeg == guess || mx * mx + my * my > reach2) {
                continue;
            }
            segmentDistance(xy, k, px, py, out);
            double d2 = out[0];
            if (d2 < best || d2 == best && k < bestSeg) {
                best = d2;
                bestSeg = k;
                bestT = out[1];
                reach = Math.sqrt(best) + reachPad;
                reach2 = reach * reach;
            }
        }
        out[0] = best;
        out[1] = bestT;
        return bestSeg;
    }

    /**
     * Squared distance from (px, py) to segment k of the chain {@code xy} and the segment's
     * parameter t ∈ [0, 1] of the nearest point, into {@code out}.
     */
    static void segmentDistance(double[] xy, int k, double px, double py, double[] out) {
        double ax = xy[2 * k];
        double ay = xy[2 * k + 1];
        double vx = xy[2 * k + 2] - ax;
        double vy = xy[2 * k + 3] - ay;
        double vv = vx * vx + vy * vy;
        double t = vv > 0 ? Math.max(0, Math.min(1, ((px - ax) * vx + (py - ay) * vy) / vv)) : 0;
        double dx = px - ax - t * vx;
        double dy = py - ay - t * vy;
        out[0] = dx * dx + dy * dy;
        out[1] = t;
    }

    /** The half-width at arc fraction {@code s}, linear between the N+1 samples. */
    double halfWidthAt(double s) {
        double f = Math.max(0, Math.min(1, s)) * (halfWidth.length - 1);
        int i = Math.min(halfWidth.length - 2, (int) f);
        return halfWidth[i] + (f - i) * (halfWidth[i + 1] - halfWidth[i]);
    }

    /**
     * Adds to {@code out} the derivative, by every parameter, of g · q where q = (1−t) p_a + t p_b
     * and g = (gx, gy) the residual's gradient by the point.
     */
    private void pointJacobian(double[] xy, double[] p, int a, int b, double t, double gx, double gy, double[] out) {
        double qx = xy[2 * a] + t * (xy[2 * b] - xy[2 * a]);
        double qy = xy[2 * a + 1] + t * (xy[2 * b + 1] - xy[2 * a + 1]);
        out[0] += gx;
        out[1] += gy;
        // rotation about the middle node: R(q − p_c) · g
        out[2] += rot(qx - xy[2 * c], qy - xy[2 * c + 1], gx, gy);
        out[3] += ((qx - xy[2 * c]) * gx + (qy - xy[2 * c + 1]) * gy) / p[3];
        for (int mIdx = 1; mIdx < n; mIdx++) {
            double wa = nodeWeight(a, mIdx);
            double wb = nodeWeight(b, mIdx);
            double f = (1 - t) * wa * rot(xy[2 * a] - xy[2 * mIdx], xy[2 * a + 1] - xy[2 * mIdx + 1], gx, gy)
                    + t * wb * rot(xy[2 * b] - xy[2 * mIdx], xy[2 * b + 1] - xy[2 * mIdx + 1], gx, gy);
            out[3 + mIdx] += f;
        }
    }

    /** +1 when turn φ_m moves node i by R(p_i − p_m), −1 when by −R(p_i − p_m), 0 when not at all. */
    private int nodeWeight(int i, int m) {
        if (m > c) {
            return i > m ? 1 : 0;
        }
        return i < m ? -1 : 0;
    }

    private static double rot(double vx, double vy, double gx, double gy) {
        return -vy * gx + vx * gy;
    }

    /** {S, ∂S/∂x, ∂S/∂y} at (x, y), bilinear; beyond the map, S falls by the distance outside it. */
    double[] sample(double x, double y) {
        double cx = Math.max(0, Math.min(w - 1.0001, x));
        double cy = Math.max(0, Math.min(h - 1.0001, y));
        int x0 = (int) cx;
        int y0 = (int) cy;
        double fx = cx - x0;
        double fy = cy - y0;
        int i = y0 * w + x0;
        double s00 = sdf[i];
        double s10 = sdf[i + 1];
        double s01 = sdf[i + w];
        double s11 = sdf[i + w + 1];
        double s = (1 - fy) * ((1 - fx) * s00 + fx * s10) + fy * ((1 - fx) * s01 + fx * s11);
        double sx = (1 - fy) * (s10 - s00) + fy * (s11 - s01);
        double sy = (1 - fx) * (s01 - s00) + fx * (s11 - s10);
        double ox = x - cx;
        double oy = y - cy;
        double out = Math.hypot(ox, oy);
        if (out > 0) {
            return new double[] {s - out, -ox / out, -oy / out};
        }
        return new double[] {s, sx, sy};
    }
}
