package org.wormsim.analyzer;

/** Whether the worm is darker or lighter than its field. */
public enum Polarity {
    /** Decided on each clip's first frame ({@link PolarityDetection}). */
    AUTO,
    /** A dark worm on a light field (bright-field microscopy). */
    DARK,
    /** A light worm on a dark field (dark-field illumination, a masked background). */
    LIGHT
}
