package org.wormsim.analyzer;

import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * What the pipeline made of one frame.
 *
 * @param status verdict
 * @param pathPx ordered centre-line pixels, full-frame coordinates, exactly when ok
 * @param maskBox where {@code mask} lies, ROI-image coordinates, or null when no worm was found
 * @param mask the worm with holes filled, cropped to {@code maskBox}, or null
 * @param skeleton the thinned mask before pruning, same box, or null when not thinned
 */
public record FrameAnalysis(FrameStatus status, Spine pathPx, Box maskBox, BinaryImage mask, BinaryImage skeleton) {
    public FrameAnalysis {
        if ((status == FrameStatus.OK) != (pathPx != null)) {
            throw new IllegalArgumentException("a path goes with status ok and only with it");
        }
    }

    static FrameAnalysis none(FrameStatus status) {
        return new FrameAnalysis(status, null, null, null, null);
    }
}
