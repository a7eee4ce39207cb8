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
    /**
     * The body is coiled or touches itself; its centre line was fitted to the silhouette
     * (analyzer {@code coils}) and explains the worm's pixels within the residual limit.
     */
    COILED,
    /**
     * A clean path whose end ran along something thinner than the worm (a track in the agar,
     * debris), or whose end jumped from the frame before's line and which the pose fitted from
     * that line explains better (a hooked head cut across); its centre line was fitted to the
     * silhouette instead (analyzer {@code coils}) and explains the worm's pixels within the
     * residual limit. Not a fold of the body.
     */
    REFITTED,
    /** The body is coiled or touches itself and no fitted centre line explains its pixels well enough. */
    UNRESOLVED,
    /**
     * On a plate of several worms: this worm touches or crosses another, and the merged region
     * holds no centre line of either; the identities are linked again when they part.
     */
    TOUCHING,
    /** The frame could not be decoded. */
    DECODE_ERROR,
    /** A centre line was found but head tracking could not tell its head end from its tail. */
    HEAD_UNKNOWN,
    /** Only the worm's position (a centroid or single point) is known, no centre line: WCON from centroid trackers. */
    CENTROID_ONLY;

    /** Whether frames of this status carry a centre line: {@link #OK}, {@link #COILED} and {@link #REFITTED}. */
    public boolean hasLine() {
        return this == OK || this == COILED || this == REFITTED;
    }

    /**
     * Whether frames of this status went through the pose fit and carry its residual: {@link
     * #COILED}, {@link #REFITTED}, {@link #UNRESOLVED}.
     */
    public boolean fitted() {
        return this == COILED || this == REFITTED || this == UNRESOLVED;
    }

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
