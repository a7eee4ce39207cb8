package org.wormsim.features;

import java.util.Locale;

/** What the worm is doing in a frame (docs/FEATURES.md, "Motion states"). */
public enum Motion {
    /** Crawling head first. */
    FORWARD,
    /** Crawling tail first (a reversal). */
    BACKWARD,
    /** Not moving. */
    PAUSED,
    /** An omega or delta turn: the body touches or folds onto itself, or bends far beyond crawling. */
    TURN,
    /** None of these can be decided (no skeleton, in between the thresholds, or too brief). */
    UNKNOWN;

    /** Token used in files, e.g. {@code forward}. */
    public String token() {
        return name().toLowerCase(Locale.ROOT);
    }
}
