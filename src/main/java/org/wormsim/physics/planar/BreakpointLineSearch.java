package org.wormsim.physics.planar;

/**
 * Exact root of a continuous, non-decreasing, piecewise-linear function φ'(α) on [0, 1] — the
 * directional derivative of a convex piecewise-quadratic objective along a search direction. The
 * caller gives φ'(0), the slope φ''(0⁺) and every breakpoint in (0, 1] with the change of slope
 * there; the root is found by walking the pieces in order of α, popping breakpoints from a binary
 * min-heap (O(m + k log m) for k pieces walked), no allocation.
 */
final class BreakpointLineSearch {
    private final double[] at;
    private final double[] delta;
    private int count;
    private boolean crossed;

    BreakpointLineSearch(int capacity) {
        at = new double[capacity];
        delta = new double[capacity];
    }

    void clear() {
        count = 0;
    }

    /** A breakpoint at α ∈ (0, 1] where the slope of φ' changes by {@code slopeChange}. */
    void add(double alpha, double slopeChange) {
        at[count] = alpha;
        delta[count] = slopeChange;
        count++;
    }

    /**
     * The smallest α in [0, 1] with φ'(α) = 0, or 1 when φ' stays negative; a root within 1e-9 of 1
     * reached without crossing a breakpoint is returned as exactly 1.
     *
     * @param f0 φ'(0) &lt; 0
     * @param s0 φ''(0⁺) ≥ 0
     */
    double root(double f0, double s0) {
        for (int i = count / 2 - 1; i >= 0; i--) {
            siftDown(i, count);
        }
        int m = count;
        double a = 0;
        double f = f0;
        double s = s0;
        crossed = false;
        while (m > 0) {
            double b = at[0];
            double fb = f + s * (b - a);
            if (fb >= 0 && s > 0) {
                return a - f / s;
            }
            a = b;
            f = fb;
            s += delta[0];
            crossed = true;
            m--;
            at[0] = at[m];
            delta[0] = delta[m];
            siftDown(0, m);
        }
        if (s > 0 && f + s * (1 - a) >= 0) {
            double r = a - f / s;
            return !crossed && r > 1 - 1e-9 ? 1 : r;
        }
        return 1;
    }

    private void siftDown(int i, int m) {
        double ka = at[i];
        double kd = delta[i];
        while (true) {
            int c = 2 * i + 1;
            if (c >= m) {
                break;
            }
            if (c + 1 < m && at[c + 1] < at[c]) {
                c++;
            }
            if (at[c] >= ka) {
                break;
            }
            at[i] = at[c];
            delta[i] = delta[c];
            i = c;
        }
        at[i] = ka;
        delta[i] = kd;
    }

    /** Whether the last {@link #root} passed a breakpoint before its answer. */
    boolean crossed() {
        return crossed;
    }
}
