package org.wormsim.features;

/**
 * A stretch of frames in one motion state.
 *
 * @param state the state
 * @param startFrame index (in the source) of its first frame
 * @param endFrame index of its last frame, inclusive
 * @param startS time of its first frame, s
 * @param endS time of its last frame, s
 */
public record MotionEvent(Motion state, int startFrame, int endFrame, double startS, double endS) {
    /** endS − startS, s. */
    public double durationS() {
        return endS - startS;
    }
}
