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
 * @param mask the worm with holes filled (on {@code loop} frames, except the agar the coil encloses),
 *     cropped to {@code maskBox}, or null
 * @param bodyPixels the worm's own pixels before its holes were filled, same box, on the frames
 *     the pose fit may take ({@code loop}, {@code too_short}), else null: a filled hole may be a
 *     light body core or agar a coil encloses too small to tell
 * @param skeleton the thinned mask before pruning, same box, or null when not thinned
 * @param endWidthsPx the body's width near the path's first and last end, px ({@link EndWidths}),
 *     exactly when ok
 * @param halfWidthsPx the body's half-width at {@value #PROFILE} points evenly spaced along the
 *     path from its first end to its last, px, exactly when ok
 */
public record FrameAnalysis(FrameStatus status, Spine pathPx, Box maskBox, BinaryImage mask, BinaryImage bodyPixels,
        BinaryImage skeleton,
        double[] endWidthsPx, double[] halfWidthsPx) {
    /** Points of the half-width profile. */
    public static final int PROFILE = 25;

    public FrameAnalysis {
        if ((status == FrameStatus.OK) != (pathPx != null) || (pathPx != null) != (endWidthsPx != null)
                || (pathPx != null) != (halfWidthsPx != null)) {
            throw new IllegalArgumentException("a path, its end widths and profile go with status ok and only with it");
        }
        endWidthsPx = endWidthsPx == null ? null : endWidthsPx.clone();
        halfWidthsPx = halfWidthsPx == null ? null : halfWidthsPx.clone();
    }

    @Override
    public double[] halfWidthsPx() {
        return halfWidthsPx == null ? null : halfWidthsPx.clone();
    }

    public boolean ok() {
        return status == FrameStatus.OK;
    }

    /** A verdict without a path. */
    FrameAnalysis(FrameStatus status, Box maskBox, BinaryImage mask, BinaryImage skeleton) {
        this(status, null, maskBox, mask, null, skeleton, null, null);
    }

    /** A verdict without a path, with the worm's own pixels for the pose fit. */
    FrameAnalysis(FrameStatus status, Box maskBox, BinaryImage mask, BinaryImage bodyPixels, BinaryImage skeleton) {
        this(status, null, maskBox, mask, bodyPixels, skeleton, null, null);
    }

    @Override
    public double[] endWidthsPx() {
        return endWidthsPx == null ? null : endWidthsPx.clone();
    }

    static FrameAnalysis none(FrameStatus status) {
        return new FrameAnalysis(status, null, null, null);
    }
}
