package org.wormsim.features;

import java.util.Arrays;

/**
 * The narrowest strip (pair of parallel lines) enclosing a set of points: its direction and
 * width. One side of the narrowest strip always lies on an edge of the convex hull, so each hull
 * edge is tried and the one whose farthest hull point is nearest wins (rotating calipers, O(h²)
 * for h hull points, h ≤ the 26 or so skeleton points). For collinear points the strip runs
 * along the points and has width 0.
 */
final class NarrowestStrip {
    /** Unit direction (ux, uy) along the strip and its width. */
    record Result(double ux, double uy, double width) {
    }

    private NarrowestStrip() {
    }

    static Result of(double[] x, double[] y) {
        int[] h = hull(x, y);
        if (h.length < 2) {
            return new Result(1, 0, 0);
        }
        double bestW = Double.POSITIVE_INFINITY;
        double bux = 1;
        double buy = 0;
        for (int e = 0; e < h.length; e++) {
            int a = h[e];
            int b = h[(e + 1) % h.length];
            double dx = x[b] - x[a];
            double dy = y[b] - y[a];
            double len = Math.hypot(dx, dy);
            if (len == 0) {
                continue;
            }
            double ux = dx / len;
            double uy = dy / len;
            double w = 0;
            for (int p : h) {
                w = Math.max(w, Math.abs(-uy * (x[p] - x[a]) + ux * (y[p] - y[a])));
            }
            if (w < bestW) {
                bestW = w;
                bux = ux;
                buy = uy;
            }
        }
        return new Result(bux, buy, Double.isFinite(bestW) ? bestW : 0);
    }

    /** Indices of the convex hull, counter-clockwise (Andrew's monotone chain). */
    private static int[] hull(double[] x, double[] y) {
        Integer[] order = new Integer[x.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (a, b) -> x[a] != x[b] ? Double.compare(x[a], x[b]) : Double.compare(y[a], y[b]));
        int n = order.length;
        int[] out = new int[2 * n];
        int k = 0;
        for (int i = 0; i < n; i++) {
            while (k >= 2 && cross(x, y, out[k - 2], out[k - 1], order[i]) <= 0) {
                k--;
            }
            out[k++] = order[i];
        }
        for (int i = n - 2, lower = k + 1; i >= 0; i--) {
            while (k >= lower && cross(x, y, out[k - 2], out[k - 1], order[i]) <= 0) {
                k--;
            }
            out[k++] = order[i];
        }
        return Arrays.copyOf(out, Math.max(1, k - 1));
    }

    private static double cross(double[] x, double[] y, int o, int a, int b) {
        return (x[a] - x[o]) * (y[b] - y[o]) - (y[a] - y[o]) * (x[b] - x[o]);
    }
}
