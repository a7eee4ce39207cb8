package org.wormsim.base;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonValue;

/**
 * The region of interest of a clip: the part of every frame that is analysed, a box in full-frame
 * pixels, or the whole frame. Written {@code x,y,w,h}, or empty for the whole frame (in settings
 * files and on the command line).
 *
 * @param box the region, or null for the whole frame
 */
public record Roi(Box box) {
    /** Every frame whole. */
    public static final Roi WHOLE_FRAME = new Roi(null);

    /** Whether the whole frame is analysed. */
    public boolean wholeFrame() {
        return box == null;
    }

    /**
     * Parses {@code x,y,w,h} (integers, x, y ≥ 0, w, h ≥ 1), or blank for the whole frame.
     *
     * @throws IllegalArgumentException saying what is wrong with {@code text}
     */
    @JsonCreator
    public static Roi parse(String text) {
        if (text.isBlank()) {
            return WHOLE_FRAME;
        }
        String[] p = text.split(",");
        if (p.length != 4) {
            throw new IllegalArgumentException("expected x,y,w,h, got '" + text + "'");
        }
        int[] v = new int[4];
        for (int i = 0; i < 4; i++) {
            try {
                v[i] = Integer.parseInt(p[i].trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("expected integers x,y,w,h, got '" + text + "'");
            }
        }
        if (v[0] < 0 || v[1] < 0 || v[2] < 1 || v[3] < 1) {
            throw new IllegalArgumentException("needs x, y >= 0 and w, h >= 1, got '" + text + "'");
        }
        return new Roi(new Box(v[0], v[1], v[2], v[3]));
    }

    /** {@code x,y,w,h}, or empty for the whole frame: what {@link #parse} reads. */
    @JsonValue
    @Override
    public String toString() {
        return box == null ? "" : box.toString();
    }
}
