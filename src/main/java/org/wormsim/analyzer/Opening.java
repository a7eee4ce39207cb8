package org.wormsim.analyzer;

import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;

/**
 * Morphological opening (erosion then dilation, Serra 1982) with a (2r+1) × (2r+1) square, OpenCV
 * {@code morphologyEx(MORPH_OPEN)}, pixels beyond the image counting as unset: removes set
 * structures narrower than 2r+1 pixels, such as the faint track an agar groove leaves behind the
 * tail or speckle touching the worm, while bodies wider than that keep their shape (corners and a
 * tapering tail tip lose up to r pixels). Radius 0 returns a copy.
 */
public final class Opening {
    private final int r;

    /** @param radiusPx r, ≥ 0 */
    public Opening(int radiusPx) {
        if (radiusPx < 0) {
            throw new org.wormsim.base.ConfigException("openingRadiusPx", "must be >= 0, got " + radiusPx);
        }
        this.r = radiusPx;
    }

    /** A new 8-bit Mat: {@code in} opened; the caller closes it. */
    public Mat apply(Mat in) {
        Mat out = new Mat();
        if (r == 0) {
            in.copyTo(out);
            return out;
        }
        try (Size s = new Size(2 * r + 1, 2 * r + 1); Point anchor = new Point(-1, -1);
                Mat kernel = opencv_imgproc.getStructuringElement(opencv_imgproc.MORPH_RECT, s, anchor);
                Scalar unset = new Scalar(0.0)) {
            opencv_imgproc.morphologyEx(in, out, opencv_imgproc.MORPH_OPEN, kernel, anchor, 1,
                    opencv_core.BORDER_CONSTANT, unset);
        }
        return out;
    }
}
