package org.wormsim.skeleton;

import java.util.Locale;

/** What became of one frame: a usable centre line, or why there is none. */
public enum FrameStatus {
    /** A centre line was found. */
    OK,
    /** No worm-sized region in the frame. */
    NO_WORM,
    /** The worm touches the image or ROI border, so its ends may be cut off. */
    TOUCHES_BORDER,
    /** The skeleton is a closed loop (coiled worm): no two ends to order. */
    LOOP,
    /** The centre line is implausibly short. */
    TOO_SHORT,
    /** The frame could not be decoded. */
    DECODE_ERROR,
    /** A centre line was found but head tracking could not tell its head end from its tail. */
    HEAD_UNKNOWN,
    /** Only the worm's position (a centroid or single point) is known, no centre line: WCON from centroid trackers. */
    CENTROID_ONLY;

    /** Token used in files, e.g. {@code no_worm}. */
    public String token() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Parses a file token; throws {@link IllegalArgumentException} naming it when unknown. */
    public static FrameStatus fromToken(String token) {
        for (FrameStatus s : values()) {
            if (s.token().equals(token)) {
                return s;
            }
        }
        throw new IllegalArgumentException("unknown frame status '" + token + "'");
    }
}
