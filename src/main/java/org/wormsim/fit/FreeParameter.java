package org.wormsim.fit;

import java.util.Locale;
import org.wormsim.base.InputException;

/**
 * One parameter the fit may change, with its bounds. The optimiser works in the unit interval:
 * u ∈ [0, 1] maps to lo + u (hi − lo) on a linear scale or lo (hi/lo)^u on a logarithmic one (for
 * strengths, stiffnesses and coefficients, whose plausible ranges span a factor rather than an
 * offset). Values are rounded to {@value #DIGITS} significant digits (integers to whole numbers)
 * before they reach the model, so the fitted file reproduces the evaluated run exactly.
 *
 * @param key a model key ({@code cpg.intervalMs}, {@code cpg.weights[3]}) or a weight-profile knot
 *     ({@code cpg.weights@j10}, see {@link WeightProfile})
 * @param lo lower bound, in the key's unit
 * @param hi upper bound, &gt; lo
 * @param log whether the scale is logarithmic (then lo &gt; 0)
 * @param integer whether values are whole numbers
 */
public record FreeParameter(String key, double lo, double hi, boolean log, boolean integer) {
    static final int DIGITS = 4;

    public FreeParameter {
        if (key == null || key.isBlank()) {
            throw new InputException("--free: empty key");
        }
        if (!Double.isFinite(lo) || !Double.isFinite(hi) || !(lo < hi)) {
            throw new InputException(String.format(Locale.ROOT, "--free %s=%s:%s: need lo < hi, both finite", key,
                    num(lo), num(hi)));
        }
        if (log && !(lo > 0)) {
            throw new InputException("--free " + key + ": a logarithmic scale needs lo > 0, got " + num(lo));
        }
    }

    /**
     * Parses {@code key=lo:hi}, optionally followed by {@code :log} or {@code :int}
     * ({@code cpg.intervalMs=80:200}, {@code muscles.fMaxNm=1e-12:8e-12:log}).
     */
    public static FreeParameter parse(String spec) {
        int eq = spec.indexOf('=');
        if (eq <= 0) {
            throw new InputException("--free " + spec + ": expected key=lo:hi[:log|:int]");
        }
        String key = spec.substring(0, eq).trim();
        String[] parts = spec.substring(eq + 1).split(":");
        if (parts.length < 2 || parts.length > 3) {
            throw new InputException("--free " + spec + ": expected key=lo:hi[:log|:int]");
        }
        double lo;
        double hi;
        try {
            lo = Double.parseDouble(parts[0].trim());
            hi = Double.parseDouble(parts[1].trim());
        } catch (NumberFormatException e) {
            throw new InputException("--free " + spec + ": lo and hi must be numbers");
        }
        String kind = parts.length == 3 ? parts[2].trim() : "";
        if (!kind.isEmpty() && !kind.equals("log") && !kind.equals("int") && !kind.equals("lin")) {
            throw new InputException("--free " + spec + ": scale must be log, lin or int, got '" + kind + "'");
        }
        return new FreeParameter(key, lo, hi, kind.equals("log"), kind.equals("int"));
    }

    /** The value at unit coordinate {@code u} (clamped to [0, 1]), rounded as the model receives it. */
    public double value(double u) {
        double c = Math.max(0, Math.min(1, u));
        double v = log ? lo * Math.pow(hi / lo, c) : lo + c * (hi - lo);
        return round(Math.max(lo, Math.min(hi, v)));
    }

    /** The unit coordinate of {@code value} (clamped into the bounds). */
    public double unit(double value) {
        double v = Math.max(lo, Math.min(hi, value));
        return log ? Math.log(v / lo) / Math.log(hi / lo) : (v - lo) / (hi - lo);
    }

    /** {@code v} rounded to whole numbers or to {@value #DIGITS} significant digits. */
    double round(double v) {
        return integer ? Math.rint(v) : significant(v);
    }

    /** {@code v} rounded to {@value #DIGITS} significant digits (half up). */
    static double significant(double v) {
        return v == 0 ? 0 : new java.math.BigDecimal(v).round(new java.math.MathContext(DIGITS)).doubleValue();
    }

    /** {@code key=lo:hi[:log|:int]}, as parsed. */
    @Override
    public String toString() {
        return key + "=" + num(lo) + ":" + num(hi) + (log ? ":log" : integer ? ":int" : "");
    }

    private static String num(double v) {
        return Double.isFinite(v) ? java.math.BigDecimal.valueOf(v).stripTrailingZeros().toString() : Double.toString(v);
    }
}
