package org.wormsim.features;

import java.util.ArrayList;
import java.util.List;

/**
 * Frequency and wavelength of the bending wave, from the bend angles θ_j(t) of the mid-body
 * joints (those whose position along the body, as a fraction s_j of its length, lies in
 * [{@value #FROM}, {@value #TO}]; all joints when fewer than three lie there). Head and tail are
 * left out because their bends are least wave-like.
 * <p>
 * <b>Frequency.</b> For each joint the mean is removed and, at a trial frequency f, the sinusoid
 * a_j cos 2πft + b_j sin 2πft is fitted by least squares (a Lomb–Scargle periodogram, which needs
 * no even sampling, so gaps are harmless). The power P(f) is the fraction of bend variance the
 * fits explain, averaged over the joints. f is scanned from 1/T (T the time spanned by the
 * frames used) to min({@value #MAX_HZ} Hz, half the mean sampling rate) in steps of 1/(4T), and
 * the best grid point is refined by golden-section search within one step. Only frames where
 * every selected joint has a bend are used; beyond {@value #MAX_FRAMES} such frames, an evenly
 * spread subset of that many is used (frequency search only).
 * <p>
 * <b>Wavelength.</b> At that frequency each joint's phase φ_j = atan2(b_j, a_j) is taken
 * (θ_j ≈ R_j cos(2πft − φ_j)), unwrapped from head to tail, and a straight line φ = k s + c is
 * fitted by least squares weighted by R_j². A travelling wave θ = Θ cos(2πft − 2πs/Λ) has
 * k = 2π/Λ, so the wavelength is Λ = 2π/|k| body lengths, measured along the body (arc length);
 * k &gt; 0 means the wave runs head → tail (forward crawling), k &lt; 0 tail → head.
 */
final class BodyWave {
    static final double FROM = 0.15;
    static final double TO = 0.85;
    static final double MAX_HZ = 3.0;
    static final int MAX_FRAMES = 1500;
    private static final int MAX_GRID = 4000;

    /**
     * The result.
     *
     * @param frequencyHz dominant frequency, Hz, NaN when there are too few frames
     * @param wavelengthBodyLengths arc-length wavelength / body length, NaN when unknown
     * @param direction +1 head → tail, −1 tail → head, 0 unknown
     * @param fit fraction of mid-body bend variance explained by the wave at that frequency, 0 … 1
     */
    record Result(double frequencyHz, double wavelengthBodyLengths, int direction, double fit) {
        static final Result NONE = new Result(Double.NaN, Double.NaN, 0, Double.NaN);
    }

    private BodyWave() {
    }

    /**
     * @param t time of each frame, s
     * @param bend bend angle per frame and joint (NaN where unknown)
     * @param jointPos position of each joint along the body, fraction of length
     */
    static Result of(double[] t, double[][] bend, double[] jointPos) {
        int[] joints = selectJoints(jointPos);
        List<Integer> rows = new ArrayList<>();
        for (int i = 0; i < t.length; i++) {
            boolean ok = true;
            for (int j : joints) {
                ok &= Double.isFinite(bend[i][j]);
            }
            if (ok) {
                rows.add(i);
            }
        }
        if (joints.length < 2 || rows.size() < 8) {
            return Result.NONE;
        }
        int step = (rows.size() + MAX_FRAMES - 1) / MAX_FRAMES;
        int m = (rows.size() + step - 1) / step;
        double[] tt = new double[m];
        double[][] y = new double[joints.length][m];
        for (int r = 0; r < m; r++) {
            int i = rows.get(r * step);
            tt[r] = t[i];
            for (int q = 0; q < joints.length; q++) {
                y[q][r] = bend[i][joints[q]];
            }
        }
        double span = tt[m - 1] - tt[0];
        if (!(span > 0)) {
            return Result.NONE;
        }
        double[] var = new double[joints.length];
        for (int q = 0; q < joints.length; q++) {
            double mean = 0;
            for (double v : y[q]) {
                mean += v / m;
            }
            for (int r = 0; r < m; r++) {
                y[q][r] -= mean;
                var[q] += y[q][r] * y[q][r];
            }
        }
        double lo = 1 / span;
        double hi = Math.min(MAX_HZ, 0.5 * (m - 1) / span);
        if (!(hi > lo)) {
            return Result.NONE;
        }
        double df = Math.max(1 / (4 * span), (hi - lo) / MAX_GRID);
        double best = lo;
        double bestP = -1;
        for (double f = lo; f <= hi; f += df) {
            double p = power(tt, y, var, f, null);
            if (p > bestP) {
                bestP = p;
                best = f;
            }
        }
        double f = refine(tt, y, var, Math.max(lo, best - df), Math.min(hi, best + df));
        double[][] ab = new double[joints.length][];
        double fit = power(tt, y, var, f, ab);
        double[] s = new double[joints.length];
        for (int q = 0; q < joints.length; q++) {
            s[q] = jointPos[joints[q]];
        }
        double k = phaseSlope(s, ab);
        double wavelength = Double.isFinite(k) && k != 0 ? 2 * Math.PI / Math.abs(k) : Double.NaN;
        return new Result(f, wavelength, Double.isFinite(k) ? (int) Math.signum(k) : 0, fit);
    }

    static int[] selectJoints(double[] pos) {
        int[] mid = java.util.stream.IntStream.range(0, pos.length)
                .filter(j -> pos[j] >= FROM && pos[j] <= TO).toArray();
        return mid.length >= 3 ? mid : java.util.stream.IntStream.range(0, pos.length).toArray();
    }

    /** Mean explained-variance fraction at {@code f}; fills {@code ab[q] = {a, b}} when given. */
    private static double power(double[] t, double[][] y, double[] var, double f, double[][] ab) {
        int m = t.length;
        double w = 2 * Math.PI * f;
        double cc = 0;
        double ss = 0;
        double cs = 0;
        double[] yc = new double[y.length];
        double[] ys = new double[y.length];
        for (int r = 0; r < m; r++) {
            double c = Math.cos(w * t[r]);
            double s = Math.sin(w * t[r]);
            cc += c * c;
            ss += s * s;
            cs += c * s;
            for (int q = 0; q < y.length; q++) {
                yc[q] += y[q][r] * c;
                ys[q] += y[q][r] * s;
            }
        }
        double det = cc * ss - cs * cs;
        if (!(det > 1e-12 * cc * ss)) {
            return 0;
        }
        double total = 0;
        for (int q = 0; q < y.length; q++) {
            double a = (yc[q] * ss - ys[q] * cs) / det;
            double b = (ys[q] * cc - yc[q] * cs) / det;
            if (ab != null) {
                ab[q] = new double[] {a, b};
            }
            total += var[q] > 0 ? (a * yc[q] + b * ys[q]) / var[q] : 0;
        }
        return total / y.length;
    }

    private static double refine(double[] t, double[][] y, double[] var, double a, double b) {
        double g = (Math.sqrt(5) - 1) / 2;
        double c = b - g * (b - a);
        double d = a + g * (b - a);
        double pc = power(t, y, var, c, null);
        double pd = power(t, y, var, d, null);
        for (int it = 0; it < 40; it++) {
            if (pc > pd) {
                b = d;
                d = c;
                pd = pc;
                c = b - g * (b - a);
                pc = power(t, y, var, c, null);
            } else {
                a = c;
                c = d;
                pc = pd;
                d = a + g * (b - a);
                pd = power(t, y, var, d, null);
            }
        }
        return 0.5 * (a + b);
    }

    /** Weighted least-squares slope of the unwrapped phase against position. */
    private static double phaseSlope(double[] s, double[][] ab) {
        double prev = Double.NaN;
        double sw = 0;
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double sxy = 0;
        for (int q = 0; q < s.length; q++) {
            double phi = Math.atan2(ab[q][1], ab[q][0]);
            if (Double.isFinite(prev)) {
                phi = prev + TimeDerivative.wrap(phi - prev);
            }
            prev = phi;
            double w = ab[q][0] * ab[q][0] + ab[q][1] * ab[q][1];
            sw += w;
            sx += w * s[q];
            sy += w * phi;
            sxx += w * s[q] * s[q];
            sxy += w * s[q] * phi;
        }
        double den = sw * sxx - sx * sx;
        return den > 0 ? (sw * sxy - sx * sy) / den : Double.NaN;
    }
}
