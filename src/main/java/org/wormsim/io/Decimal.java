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

    private static final java.util.regex.Pattern NUMBER = java.util.regex.Pattern.compile("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]{1,5})?");
    private static final java.util.regex.Pattern INTEGER = java.util.regex.Pattern.compile("-?[0-9]{1,12}");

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
        if (!NUMBER.matcher(text).matches()) {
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
        if (!INTEGER.matcher(text).matches()) {
            throw new IllegalArgumentException(what + " '" + org.wormsim.base.TextLines.printable(text) + "' is not an integer");
        }
        try {
            return Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " '" + org.wormsim.base.TextLines.printable(text) + "' is out of range");
        }
    }

    public static String format(double v, int digits) {
        return append(new StringBuilder(), v, digits).toString();
    }
}
