package org.wormsim.features;

import java.util.Arrays;

/**
 * Summary statistics of one feature over the frames of a clip, computed over the finite values
 * only (frames without a skeleton or without a derivative are NaN and left out).
 *
 * @param n number of finite values
 * @param mean arithmetic mean, NaN when n = 0
 * @param sd sample standard deviation √(Σ(x−mean)²/(n−1)), NaN when n &lt; 2
 * @param median middle value (mean of the two middle values for even n), NaN when n = 0
 * @param meanAbs mean of |x|, NaN when n = 0
 */
public record Stats(int n, double mean, double sd, double median, double meanAbs) {
    /** Statistics of the finite entries of {@code values}. */
    public static Stats of(double[] values) {
        double[] v = Arrays.stream(values).filter(Double::isFinite).toArray();
        int n = v.length;
        if (n == 0) {
            return new Stats(0, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
        }
        double sum = 0;
        double sumAbs = 0;
        for (double x : v) {
            sum += x;
            sumAbs += Math.abs(x);
        }
        double mean = sum / n;
        double ss = 0;
        for (double x : v) {
            ss += (x - mean) * (x - mean);
        }
        Arrays.sort(v);
        double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        return new Stats(n, mean, n > 1 ? Math.sqrt(ss / (n - 1)) : Double.NaN, median, sumAbs / n);
    }
}
