package org.wormsim.base;

import java.util.Locale;

/**
 * The range check of every setting: a value outside [lo, hi] (or not finite) is a {@link ConfigException}
 * naming the field, the range and why the range holds.
 */
public final class Bounds {
    private Bounds() {
    }

    /** {@code v} in [lo, hi]; {@code why} says what the range stands for. */
    public static double check(String field, double v, double lo, double hi, String why) {
        if (!Double.isFinite(v) || v < lo || v > hi) {
            throw new ConfigException(field, "must be in [" + show(lo) + ", " + show(hi) + "] (" + why + "), got " + v);
        }
        return v;
    }

    /** {@code v} a fraction in [0, 1); {@code why} says of what. */
    public static double fraction(String field, double v, String why) {
        if (!(v >= 0 && v < 1)) {
            throw new ConfigException(field, "must be in [0, 1) (" + why + "), got " + v);
        }
        return v;
    }

    /** {@code v} in [lo, hi] for a whole number. */
    public static int check(String field, int v, int lo, int hi, String why) {
        if (v < lo || v > hi) {
            throw new ConfigException(field, "must be in [" + lo + ", " + hi + "] (" + why + "), got " + v);
        }
        return v;
    }

    /** Most worker threads any command takes: far more than any machine's cores. */
    public static final int MAX_THREADS = 4096;

    /** {@code --threads N}: all cores when not given, else N in [1, {@value #MAX_THREADS}]. */
    public static int threads(Integer given) {
        return given == null ? Runtime.getRuntime().availableProcessors()
                : check("--threads", given, 1, MAX_THREADS, "more threads than a machine's cores only cost memory");
    }

    /** A bound as people write it: {@code 1e-16}, {@code 0.01}, {@code 10000}, {@code 1.571}. */
    public static String show(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e7) {
            return Long.toString((long) v);
        }
        String[] f = String.format(Locale.ROOT, "%.4g", v).split("e");
        String mantissa = f[0].contains(".") ? f[0].replaceAll("\\.?0+$", "") : f[0];
        return f.length == 1 ? mantissa : mantissa + "e" + Integer.parseInt(f[1].replace("+", ""));
    }
}
