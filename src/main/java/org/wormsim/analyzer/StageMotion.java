package org.wormsim.analyzer;

import org.bytedeco.javacpp.DoublePointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point2d;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.video.MatImages;

/**
 * Background (stage) motion between two consecutive frames, by phase correlation (Kuglin &amp;
 * Hines 1975; OpenCV {@code phaseCorrelate}, sub-pixel peak, Hanning window). Each frame is
 * high-passed (minus its {@value #BLUR} × {@value #BLUR} box mean), so that the agar's texture, not
 * uneven illumination, carries the signal, and the worm's boxes in both frames, grown by
 * {@code marginPx}, are set to 0 in both, so that the worm's own motion does not pull the estimate.
 * Stateless apart from its settings; each call allocates its own Mats.
 */
public final class StageMotion {
    /** Side of the box filter of the high-pass, px. */
    static final int BLUR = 15;
    private final int marginPx;

    /**
     * The shift of the background from the earlier frame to the later, px (x right, y down): a
     * point of the plate seen at p in the earlier frame is at p + (dx, dy) in the later one.
     *
     * @param dx shift along x, px
     * @param dy shift along y, px
     * @param response height of the correlation peak, 0 … 1 (small: unreliable)
     */
    public record Shift(double dx, double dy, double response) {
    }

    /** @param marginPx margin around the worm's boxes left out of the correlation, px, ≥ 0 */
    public StageMotion(int marginPx) {
        if (marginPx < 0) {
            throw new IllegalArgumentException("margin must be >= 0, got " + marginPx);
        }
        this.marginPx = marginPx;
    }

    /**
     * @param earlier the earlier frame
     * @param later the later frame, the same size
     * @param worms the worm's boxes in either frame (image coordinates), each may be null
     */
    public Shift apply(GrayImage earlier, GrayImage later, Box... worms) {
        if (earlier.width() != later.width() || earlier.height() != later.height()) {
            throw new IllegalArgumentException("frames differ in size");
        }
        try (Mat a = prepared(earlier, worms); Mat b = prepared(later, worms); Mat win = new Mat();
                Size size = new Size(a.cols(), a.rows()); DoublePointer resp = new DoublePointer(1)) {
            opencv_imgproc.createHanningWindow(win, size, opencv_core.CV_32F);
            try (Point2d p = opencv_imgproc.phaseCorrelate(a, b, win, resp)) {
                return new Shift(p.x(), p.y(), resp.get());
            }
        }
    }

    private Mat prepared(GrayImage g, Box[] worms) {
        Mat f = new Mat();
        try (Mat m = MatImages.toMat(g); Mat mean = new Mat(); Size k = new Size(BLUR, BLUR)) {
            m.convertTo(f, opencv_core.CV_32F);
            opencv_imgproc.blur(f, mean, k);
            opencv_core.subtract(f, mean, f);
        }
        for (Box w : worms) {
            if (w == null) {
                continue;
            }
            int x0 = Math.max(0, w.x() - marginPx);
            int y0 = Math.max(0, w.y() - marginPx);
            int x1 = Math.min(g.width(), w.right() + marginPx);
            int y1 = Math.min(g.height(), w.bottom() + marginPx);
            if (x1 > x0 && y1 > y0) {
                try (Rect r = new Rect(x0, y0, x1 - x0, y1 - y0); Scalar zero = new Scalar(0.0)) {
                    opencv_imgproc.rectangle(f, r, zero, opencv_imgproc.FILLED, opencv_imgproc.LINE_8, 0);
                }
            }
        }
        return f;
    }
}
