package org.wormsim.analyzer;

import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatExpr;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;

/**
 * Fills holes: every unset pixel that is not 4-connected to the image's edge becomes set, so the
 * worm's bright core or enclosed agar becomes worm. OpenCV {@code floodFill} (4-connected) from a
 * corner of the image padded by one unset pixel marks the outside; everything else is the filled
 * region. 4-connectivity for the background goes with 8 for the worm (a digital Jordan curve:
 * Rosenfeld 1970).
 */
public final class HoleFilling {
    private static final int OUTSIDE = 128;

    /** A new 8-bit Mat of {@code in}'s size: {@code in} with its holes set; the caller closes it. */
    public Mat apply(Mat in) {
        Mat out = new Mat();
        try (Mat padded = new Mat(); Scalar zero = new Scalar(0.0); Point corner = new Point(0, 0);
                Scalar outside = new Scalar(OUTSIDE); Rect inner = new Rect(1, 1, in.cols(), in.rows())) {
            opencv_core.copyMakeBorder(in, padded, 1, 1, 1, 1, opencv_core.BORDER_CONSTANT, zero);
            opencv_imgproc.floodFill(padded, corner, outside);
            try (MatExpr inside = opencv_core.notEquals(padded, OUTSIDE); Mat filled = inside.asMat();
                    Mat view = new Mat(filled, inner)) {
                view.copyTo(out);
            }
        }
        return out;
    }
}
