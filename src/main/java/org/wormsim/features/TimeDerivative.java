package org.wormsim.features;

/**
 * Rate of change of a per-frame quantity x_i sampled at times t_i (frames in file order; a NaN
 * value marks a frame without data). Central difference (x_{i+1} − x_{i−1}) / (t_{i+1} − t_{i−1})
 * where both neighbouring frames have data; a one-sided difference to the one neighbour that has
 * data at the ends of a run; NaN for an isolated frame. Differences never bridge a frame without
 * data, so a gap in the recording is not read as motion. For angles, each difference is wrapped
 * into (−π, π] first.
 */
final class TimeDerivative {
    private TimeDerivative() {
    }

    static double[] of(double[] t, double[] x, boolean angle) {
        int n = x.length;
        double[] d = new double[n];
        for (int i = 0; i < n; i++) {
            if (!Double.isFinite(x[i])) {
                d[i] = Double.NaN;
                continue;
            }
            boolean prev = i > 0 && Double.isFinite(x[i - 1]) && t[i] > t[i - 1];
            boolean next = i + 1 < n && Double.isFinite(x[i + 1]) && t[i + 1] > t[i];
            int a = prev ? i - 1 : i;
            int b = next ? i + 1 : i;
            if (a == b) {
                d[i] = Double.NaN;
                continue;
            }
            double dx = x[b] - x[a];
            if (angle) {
                dx = wrap(dx);
            }
            d[i] = dx / (t[b] - t[a]);
        }
        return d;
    }

    /** {@code a} wrapped into (−π, π]. */
    static double wrap(double a) {
        double w = Math.IEEEremainder(a, 2 * Math.PI);
        return w <= -Math.PI ? w + 2 * Math.PI : w;
    }
}
