package org.wormsim.analyzer;

import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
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
 * @param endWidthsPx the body's width near the path's first and last end, px ({@link EndWidths}),
 *     exactly when ok
 */
public record FrameAnalysis(FrameStatus status, Spine pathPx, Box maskBox, BinaryImage mask, BinaryImage skeleton,
        double[] endWidthsPx) {
    public FrameAnalysis {
        if ((status == FrameStatus.OK) != (pathPx != null) || (pathPx != null) != (endWidthsPx != null)) {
            throw new IllegalArgumentException("a path and its end widths go with status ok and only with it");
        }
        endWidthsPx = endWidthsPx == null ? null : endWidthsPx.clone();
    }

    public boolean ok() {
        return status == FrameStatus.OK;
    }

    /** A verdict without a path. */
    FrameAnalysis(FrameStatus status, Box maskBox, BinaryImage mask, BinaryImage skeleton) {
        this(status, null, maskBox, mask, skeleton, null);
    }

    @Override
    public double[] endWidthsPx() {
        return endWidthsPx == null ? null : endWidthsPx.clone();
    }

    static FrameAnalysis none(FrameStatus status) {
        return new FrameAnalysis(status, null, null, null);
    }
}
