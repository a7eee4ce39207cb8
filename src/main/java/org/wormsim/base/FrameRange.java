package org.wormsim.base;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonValue;

/**
 * Which frames of a clip are read: indices {@code from} to {@code to}, inclusive, or to the end.
 * Written {@code from:to} with either side optional ({@code 0:180}, {@code 100:}, {@code :59}),
 * or {@code all}.
 *
 * @param from first frame index, ≥ 0
 * @param to last frame index, ≥ from, or {@link #END}
 */
public record FrameRange(int from, int to) {
    /** {@code to} of a range that runs to the clip's end. */
    public static final int END = -1;
    /** Every frame. */
    public static final FrameRange ALL = new FrameRange(0, END);

    public FrameRange {
        if (from < 0 || to < END || (to != END && to < from)) {
            throw new IllegalArgumentException("needs 0 <= from <= to, got " + from + ":" + (to == END ? "" : to));
        }
    }

    /** Whether the range runs to the clip's end. */
    public boolean toEnd() {
        return to == END;
    }

    /**
     * Parses {@code from:to} (inclusive, either side may be empty) or {@code all}.
     *
     * @throws IllegalArgumentException saying what is wrong with {@code text}
     */
    @JsonCreator
    public static FrameRange parse(String text) {
        if (text.equals("all")) {
            return ALL;
        }
        int c = text.indexOf(':');
        if (c < 0) {
            throw new IllegalArgumentException("expected from:to or all, got '" + text + "'");
        }
        int from;
        int to;
        try {
            String a = text.substring(0, c).trim();
            String b = text.substring(c + 1).trim();
            from = a.isEmpty() ? 0 : Integer.parseInt(a);
            to = b.isEmpty() ? END : Integer.parseInt(b);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("expected integers from:to, got '" + text + "'");
        }
        if (from < 0 || (to != END && to < from) || to < END) {
            throw new IllegalArgumentException("needs 0 <= from <= to, got '" + text + "'");
        }
        return new FrameRange(from, to);
    }

    /** {@code all}, or {@code from:to} with an empty right side for a range to the end. */
    @JsonValue
    @Override
    public String toString() {
        return equals(ALL) ? "all" : from + ":" + (to == END ? "" : String.valueOf(to));
    }
}
