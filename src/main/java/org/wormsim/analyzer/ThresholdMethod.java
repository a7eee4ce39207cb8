package org.wormsim.analyzer;

/** How a frame is binarized into worm and background. */
public enum ThresholdMethod {
    /** The 3×3 rule against the background's level and noise ({@link LocalThreshold}). */
    LOCAL,
    /** OpenCV's mean-of-block adaptive threshold ({@link AdaptiveThreshold}). */
    ADAPTIVE
}
