package org.wormsim.skeleton;

/**
 * Where the head is in one frame of a clip, as a user clicked it or as chosen from motion.
 *
 * @param frame frame index the tag refers to, ≥ 0
 * @param xPx head position x, full-frame pixels
 * @param yPx head position y, full-frame pixels
 * @param source who chose it
 * @param confidence 0 … 1; 1 for a manual tag
 */
public record HeadTag(int frame, double xPx, double yPx, Source source, double confidence) {
    /** Who chose the head. */
    public enum Source {
        MANUAL, AUTO
    }

    public HeadTag {
        if (frame < 0 || !Double.isFinite(xPx) || !Double.isFinite(yPx)) {
            throw new IllegalArgumentException("head tag needs a frame >= 0 and a finite position");
        }
        if (!(confidence >= 0 && confidence <= 1)) {
            throw new IllegalArgumentException("head tag confidence must be in [0, 1], got " + confidence);
        }
    }
}
