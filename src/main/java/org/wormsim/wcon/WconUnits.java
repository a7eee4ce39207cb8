package org.wormsim.wcon;

import java.util.Arrays;
import java.util.Locale;
import java.util.Map;

/**
 * Parses WCON unit strings (docs/FORMATS.md, "WCON"): base units by abbreviation or full name
 * (s/sec, min, h, d; m, in, micron; r/rad, deg; K, C, F; g; Hz; %), SI prefixes from pico to tera,
 * the abbreviated prefix only with the abbreviated unit and the full one with the full name ({@code
 * ms}, {@code millisecond}; micro as {@code u}, {@code µ} or {@code μ}), positive scalar factors
 * ({@code 0.04*s}, {@code in/72}), and compound units joined by {@code *} and {@code /} with
 * integer powers {@code ^} and parentheses ({@code mm/s}, {@code um^2}, {@code 1/s}). Written by
 * hand: no maintained Java library parses this grammar.
 * {@code px}/{@code pixel(s)} is accepted as a non-standard length for files in image pixels.
 */
public final class WconUnits {
    /** Base quantities of a unit's dimension vector. */
    private static final int TIME = 0;
    private static final int LENGTH = 1;
    private static final int ANGLE = 2;
    private static final int TEMPERATURE = 3;
    private static final int MASS = 4;
    private static final int PIXEL = 5;

    /**
     * A parsed unit: SI value = value · factor + offset (offset only for °C and °F).
     *
     * @param text the string as written
     * @param dims powers of time, length, angle, temperature, mass and pixel
     * @param factor multiplier to SI (s, m, rad, K, kg; 1 for a pixel)
     * @param offset additive term to SI, 0 except for C and F
     */
    public record Unit(String text, int[] dims, double factor, double offset) {
        public Unit {
            dims = dims.clone();
        }

        @Override
        public int[] dims() {
            return dims.clone();
        }

        public boolean isTime() {
            return Arrays.equals(dims, base(TIME));
        }

        /** A physical length (m, in, micron, … with prefixes). */
        public boolean isLength() {
            return Arrays.equals(dims, base(LENGTH));
        }

        /** The non-standard image pixel. */
        public boolean isPixel() {
            return Arrays.equals(dims, base(PIXEL));
        }

        public double toSi(double v) {
            return v * factor + offset;
        }
    }

    private record Base(int dim, double factor, double offset, boolean prefixable) {
    }

    private static final Map<String, Base> ABBREVIATED = Map.ofEntries(
            Map.entry("s", new Base(TIME, 1, 0, true)), Map.entry("sec", new Base(TIME, 1, 0, true)),
            Map.entry("min", new Base(TIME, 60, 0, false)),
            Map.entry("h", new Base(TIME, 3600, 0, false)), Map.entry("d", new Base(TIME, 86400, 0, false)),
            Map.entry("m", new Base(LENGTH, 1, 0, true)), Map.entry("in", new Base(LENGTH, 0.0254, 0, false)),
            Map.entry("rad", new Base(ANGLE, 1, 0, true)), Map.entry("r", new Base(ANGLE, 1, 0, true)),
            Map.entry("deg", new Base(ANGLE, Math.PI / 180, 0, false)),
            Map.entry("K", new Base(TEMPERATURE, 1, 0, true)), Map.entry("C", new Base(TEMPERATURE, 1, 273.15, false)),
            Map.entry("F", new Base(TEMPERATURE, 5.0 / 9, 273.15 - 32 * 5.0 / 9, false)),
            Map.entry("g", new Base(MASS, 1e-3, 0, true)), Map.entry("Hz", new Base(-1 - TIME, 1, 0, true)),
            Map.entry("%", new Base(-100, 0.01, 0, false)), Map.entry("px", new Base(PIXEL, 1, 0, false)));
    private static final Map<String, Base> FULL = Map.ofEntries(
            Map.entry("second", ABBREVIATED.get("s")), Map.entry("minute", ABBREVIATED.get("min")),
            Map.entry("hour", ABBREVIATED.get("h")), Map.entry("day", ABBREVIATED.get("d")),
            Map.entry("metre", ABBREVIATED.get("m")), Map.entry("meter", ABBREVIATED.get("m")),
            Map.entry("inch", ABBREVIATED.get("in")), Map.entry("micron", new Base(LENGTH, 1e-6, 0, false)),
            Map.entry("radian", ABBREVIATED.get("rad")), Map.entry("degree", ABBREVIATED.get("deg")),
            Map.entry("kelvin", ABBREVIATED.get("K")), Map.entry("celsius", ABBREVIATED.get("C")),
            Map.entry("centigrade", ABBREVIATED.get("C")),
            Map.entry("fahrenheit", ABBREVIATED.get("F")), Map.entry("gram", ABBREVIATED.get("g")),
            Map.entry("hertz", ABBREVIATED.get("Hz")), Map.entry("percent", ABBREVIATED.get("%")),
            Map.entry("pixel", ABBREVIATED.get("px")));
    private static final Map<String, Double> SHORT_PREFIX = Map.ofEntries(Map.entry("p", 1e-12),
            Map.entry("n", 1e-9), Map.entry("u", 1e-6), Map.entry("µ", 1e-6), Map.entry("μ", 1e-6),
            Map.entry("m", 1e-3), Map.entry("c", 1e-2), Map.entry("d", 1e-1), Map.entry("k", 1e3),
            Map.entry("M", 1e6), Map.entry("G", 1e9), Map.entry("T", 1e12));
    private static final Map<String, Double> FULL_PREFIX = Map.ofEntries(Map.entry("pico", 1e-12),
            Map.entry("nano", 1e-9), Map.entry("micro", 1e-6), Map.entry("milli", 1e-3), Map.entry("centi", 1e-2),
            Map.entry("deci", 1e-1), Map.entry("kilo", 1e3), Map.entry("mega", 1e6), Map.entry("giga", 1e9),
            Map.entry("tera", 1e12));

    private WconUnits() {
    }

    /**
     * Parses {@code text}.
     *
     * @throws IllegalArgumentException naming the part that is not a unit
     */
    public static Unit parse(String text) {
        Parser p = new Parser(text);
        Unit u = p.expression();
        p.skipSpace();
        if (p.pos < text.length()) {
            throw new IllegalArgumentException("unexpected '" + text.substring(p.pos) + "'");
        }
        return new Unit(text, u.dims(), u.factor(), u.offset());
    }

    private static int[] base(int dim) {
        int[] d = new int[6];
        if (dim >= 0) {
            d[dim] = 1;
        } else if (dim != -100) {
            d[-1 - dim] = -1;
        }
        return d;
    }

    /** A single named unit, with its prefix if any. */
    private static Unit named(String name) {
        Base b = lookup(name);
        if (b != null) {
            return new Unit(name, base(b.dim()), b.factor(), b.offset());
        }
        for (Map.Entry<String, Double> p : SHORT_PREFIX.entrySet()) {
            Base rest = name.startsWith(p.getKey()) ? ABBREVIATED.get(name.substring(p.getKey().length())) : null;
            if (rest != null && rest.prefixable()) {
                return new Unit(name, base(rest.dim()), p.getValue() * rest.factor(), 0);
            }
        }
        String lower = name.toLowerCase(Locale.ROOT);
        for (Map.Entry<String, Double> p : FULL_PREFIX.entrySet()) {
            Base rest = lower.startsWith(p.getKey()) ? full(lower.substring(p.getKey().length())) : null;
            if (rest != null && rest.prefixable()) {
                return new Unit(name, base(rest.dim()), p.getValue() * rest.factor(), 0);
            }
        }
        throw new IllegalArgumentException("'" + name + "' is not a unit (s, min, h, d, m, in, micron, rad, deg, K, C, F, g,"
                + " Hz, %, with SI prefixes p … T, abbreviated or in full, or a number)");
    }

    private static Base lookup(String name) {
        Base b = ABBREVIATED.get(name);
        return b != null ? b : full(name.toLowerCase(Locale.ROOT));
    }

    /** A full name, singular or plural ("metres", "inches"). */
    private static Base full(String lower) {
        Base b = FULL.get(lower);
        if (b == null && lower.endsWith("es")) {
            b = FULL.get(lower.substring(0, lower.length() - 2));
        }
        if (b == null && lower.endsWith("s")) {
            b = FULL.get(lower.substring(0, lower.length() - 1));
        }
        return b;
    }

    private static Unit times(Unit a, Unit b, int sign) {
        if (a.offset() != 0 || b.offset() != 0) {
            throw new IllegalArgumentException("C and F cannot be part of a compound unit");
        }
        int[] d = a.dims();
        int[] e = b.dims();
        for (int i = 0; i < d.length; i++) {
            d[i] += sign * e[i];
        }
        return new Unit(a.text(), d, sign > 0 ? a.factor() * b.factor() : a.factor() / b.factor(), 0);
    }

    /** A scalar factor: a decimal number, e.g. {@code 1}, {@code 0.04}, {@code 72}, {@code 2.5e-3}. */
    private static final java.util.regex.Pattern SCALAR = java.util.regex.Pattern.compile("[0-9]*\\.?[0-9]+([eE][-+]?[0-9]+)?");

    /**
     * Recursive descent: expression := term (('*' | '/') term)*; term := atom ('^' integer)?; atom
     * := a unit name, a scalar factor, or a parenthesised expression.
     */
    private static final class Parser {
        private final String s;
        private int pos;

        Parser(String s) {
            this.s = s;
        }

        void skipSpace() {
            while (pos < s.length() && s.charAt(pos) == ' ') {
                pos++;
            }
        }

        Unit expression() {
            Unit u = term();
            for (skipSpace(); pos < s.length() && (s.charAt(pos) == '*' || s.charAt(pos) == '/'); skipSpace()) {
                int sign = s.charAt(pos++) == '*' ? 1 : -1;
                u = times(u, term(), sign);
            }
            return u;
        }

        Unit term() {
            Unit u = atom();
            skipSpace();
            if (pos < s.length() && s.charAt(pos) == '^') {
                pos++;
                skipSpace();
                int start = pos;
                if (pos < s.length() && (s.charAt(pos) == '-' || s.charAt(pos) == '+')) {
                    pos++;
                }
                while (pos < s.length() && Character.isDigit(s.charAt(pos))) {
                    pos++;
                }
                int power;
                try {
                    power = Integer.parseInt(s.substring(start, pos));
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("'^' needs an integer power");
                }
                Unit r = new Unit(u.text(), new int[6], 1, 0);
                for (int i = 0; i < Math.abs(power); i++) {
                    r = times(r, u, 1);
                }
                u = power >= 0 ? r : times(new Unit(u.text(), new int[6], 1, 0), r, -1);
            }
            return u;
        }

        Unit atom() {
            skipSpace();
            if (pos < s.length() && s.charAt(pos) == '(') {
                pos++;
                Unit u = expression();
                skipSpace();
                if (pos >= s.length() || s.charAt(pos) != ')') {
                    throw new IllegalArgumentException("missing ')'");
                }
                pos++;
                return u;
            }
            int start = pos;
            while (pos < s.length() && "*/^() ".indexOf(s.charAt(pos)) < 0) {
                pos++;
            }
            String name = s.substring(start, pos);
            if (name.isEmpty()) {
                if (start == 0 && pos == s.length()) {
                    return new Unit("", new int[6], 1, 0);
                }
                throw new IllegalArgumentException("a unit is missing before '" + s.substring(pos) + "'");
            }
            if (SCALAR.matcher(name).matches()) {
                double factor = Double.parseDouble(name);
                if (!(factor > 0) || Double.isInfinite(factor)) {
                    throw new IllegalArgumentException("the scalar factor '" + name + "' must be a positive number");
                }
                return new Unit(name, new int[6], factor, 0);
            }
            return named(name);
        }
    }
}
