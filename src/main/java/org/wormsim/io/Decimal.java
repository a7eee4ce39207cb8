package org.wormsim.io;

/**
 * Locale-free fixed-point formatting, identical on every machine (used for byte-stable files), and
 * the strict parsing of the numbers such files hold.
 * Every finite value is written as itself: magnitudes whose scaled value would not fit a long
 * exactly go through {@link java.math.BigDecimal}, so no number is ever written as another one.
 */
public final class Decimal {
    private static final long[] POW = {1, 10, 100, 1000, 10_000, 100_000, 1_000_000};
    /** 2^53: below it a scaled double rounds to a long exactly. */
    private static final double EXACT_LIMIT = 9007199254740992.0;


    private Decimal() {
    }

    /** Appends {@code v} rounded half away from zero to {@code digits} (0–6) decimals. */
    public static StringBuilder append(StringBuilder b, double v, int digits) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException("not a finite number: " + v);
        }
        long scale = POW[digits];
        if (Math.abs(v) * scale >= EXACT_LIMIT) {
            return b.append(new java.math.BigDecimal(v).setScale(digits, java.math.RoundingMode.HALF_UP).toPlainString());
        }
        long q = Math.round(Math.abs(v) * scale);
        if (v < 0 && q != 0) {
            b.append('-');
        }
        b.append(q / scale);
        if (digits > 0) {
            b.append('.');
            String frac = Long.toString(q % scale);
            for (int i = frac.length(); i < digits; i++) {
                b.append('0');
            }
            b.append(frac);
        }
        return b;
    }

    /**
     * Parses a finite decimal number as the project's files write it: an optional {@code -}, digits
     * with an optional fraction, an optional exponent ({@code 12}, {@code -0.5}, {@code 1.0E-4}).
     *
     * @throws IllegalArgumentException naming {@code text} when it is anything else (NaN, Infinity,
     *     hexadecimal, blanks) or too large for a double
     */
    public static double parse(String text) {
        if (!plain(text)) {
            throw new IllegalArgumentException("'" + org.wormsim.base.TextLines.printable(text) + "' is not a number");
        }
        double v = Double.parseDouble(text);
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException("'" + org.wormsim.base.TextLines.printable(text) + "' is out of range");
        }
        return v;
    }

    /** Parses a decimal integer; {@code what} names it in the message when {@code text} is not one. */
    public static int parseInt(String text, String what) {
        int digits = text.startsWith("-") ? text.length() - 1 : text.length();
        if (!plain(text) || digits > 12 || text.indexOf('.') >= 0 || text.indexOf('e') >= 0 || text.indexOf('E') >= 0) {
            throw new IllegalArgumentException(what + " '" + org.wormsim.base.TextLines.printable(text) + "' is not an integer");
        }
        try {
            return Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " '" + org.wormsim.base.TextLines.printable(text) + "' is out of range");
        }
    }

    /** Whether {@code s} is {@code -?digits(.digits)?([eE][-+]?digits)?}, at most 5 exponent digits. */
    private static boolean plain(String s) {
        int n = s.length();
        int i = n > 0 && s.charAt(0) == '-' ? 1 : 0;
        int start = i;
        i = digits(s, i);
        if (i == start) {
            return false;
        }
        if (i < n && s.charAt(i) == '.') {
            int f = ++i;
            i = digits(s, i);
            if (i == f) {
                return false;
            }
        }
        if (i < n && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            if (i < n && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
                i++;
            }
            int e = i;
            i = digits(s, i);
            if (i == e || i - e > 5) {
                return false;
            }
        }
        return i == n;
    }

    private static int digits(String s, int i) {
        while (i < s.length() && s.charAt(i) >= '0' && s.charAt(i) <= '9') {
            i++;
        }
        return i;
    }

    public static String format(double v, int digits) {
        return append(new StringBuilder(), v, digits).toString();
    }
}
