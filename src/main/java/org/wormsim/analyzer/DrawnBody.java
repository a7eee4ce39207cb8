package org.wormsim.analyzer;

import org.bytedeco.javacpp.BytePointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.wormsim.base.BinaryImage;

/**
 * The pose fit's verdict images ({@link PoseFit}): a silhouette framed in background, sealed, and
 * a chain drawn with its half-widths against it (OpenCV discs and quadrilaterals, one-pixel
 * margins). No state.
 */
final class DrawnBody {
    private DrawnBody() {
    }

    /** {@code mask} with {@code pad} pixels of background round it, 0/255, {@code w × h}. */
    static Mat padded(BinaryImage mask, int pad, int w, int h) {
        Mat m = new Mat(h, w, opencv_core.CV_8UC1, new Scalar(0.0));
        byte[] row = new byte[w];
        for (int y = 0; y < mask.height(); y++) {
            java.util.Arrays.fill(row, (byte) 0);
            for (int x = 0; x < mask.width(); x++) {
                if (mask.get(x, y)) {
                    row[x + pad] = (byte) 255;
                }
            }
            new BytePointer(m.ptr(y + pad)).put(row, 0, w);
        }
        return m;
    }

    /**
     * The fitted body drawn (a disc of the half-width at each node, the quadrilateral between
     * neighbouring nodes' discs) against the silhouette {@code m}: the worm's own pixels ({@code
     * own}) more than a pixel from the drawn body, plus drawn pixels more than a pixel from the
     * silhouette, over the worm's own area.
     */
    static double residual(Mat m, Mat own, double[] nodes, double[] half, int area) {
        Mat drawn = new Mat(m.rows(), m.cols(), opencv_core.CV_8UC1, new Scalar(0.0));
        int shift = 4;
        double f = 1 << shift;
        Scalar white = new Scalar(255.0);
        int n = half.length - 1;
        for (int i = 0; i <= n; i++) {
            int r = (int) Math.round(Math.max(0.5, half[i]) * f);
            opencv_imgproc.circle(drawn, new Point((int) Math.round(nodes[2 * i] * f), (int) Math.round(nodes[2 * i + 1] * f)),
                    r, white, -1, opencv_imgproc.LINE_8, shift);
            if (i < n) {
                double dx = nodes[2 * i + 2] - nodes[2 * i];
                double dy = nodes[2 * i + 3] - nodes[2 * i + 1];
                double len = Math.max(1e-9, Math.hypot(dx, dy));
                double nx = -dy / len;
                double ny = dx / len;
                int[] xy = {
                    (int) Math.round((nodes[2 * i] + nx * half[i]) * f), (int) Math.round((nodes[2 * i + 1] + ny * half[i]) * f),
                    (int) Math.round((nodes[2 * i + 2] + nx * half[i + 1]) * f),
                    (int) Math.round((nodes[2 * i + 3] + ny * half[i + 1]) * f),
                    (int) Math.round((nodes[2 * i + 2] - nx * half[i + 1]) * f),
                    (int) Math.round((nodes[2 * i + 3] - ny * half[i + 1]) * f),
                    (int) Math.round((nodes[2 * i] - nx * half[i]) * f), (int) Math.round((nodes[2 * i + 1] - ny * half[i]) * f)};
                opencv_imgproc.fillConvexPoly(drawn, new Point(new org.bytedeco.javacpp.IntPointer(xy)), 4, white,
                        opencv_imgproc.LINE_8, shift);
            }
        }
        Mat grownDrawn = new Mat();
        Mat grownWorm = new Mat();
        Mat kernel = opencv_imgproc.getStructuringElement(opencv_imgproc.MORPH_RECT, new org.bytedeco.opencv.opencv_core.Size(3, 3));
        opencv_imgproc.dilate(drawn, grownDrawn, kernel);
        opencv_imgproc.dilate(m, grownWorm, kernel);
        Mat missed = new Mat();
        Mat extra = new Mat();
        opencv_core.subtract(own, grownDrawn, missed);
        opencv_core.subtract(drawn, grownWorm, extra);
        return (opencv_core.countNonZero(missed) + opencv_core.countNonZero(extra)) / (double) Math.max(1, area);
    }

    /**
     * The silhouette {@code m} closed with a square of side 2⌊h/2⌋ + 1, h the worm's largest
     * half-width (a gap up to about h px wide is bridged), and its holes then filled: a light body
     * core that reaches the outline, at a thin tail or where the flanks part, is a channel, not a
     * hole, so hole filling leaves it open and a third of the body reads as background. The
     * verdict and the silhouette's area judge the drawn body against this; the fit runs on the
     * frame's silhouette, and again on this one only when its verdict fails (sealing also bridges
     * narrow agar between body parts that cross, which misleads the fit there).
     */
    static Mat sealed(Mat m, double maxHalfWidthPx) {
        int side = 2 * (int) Math.floor(maxHalfWidthPx / 2) + 1;
        Mat closed = new Mat();
        try (Mat kernel = opencv_imgproc.getStructuringElement(opencv_imgproc.MORPH_RECT,
                new org.bytedeco.opencv.opencv_core.Size(side, side))) {
            opencv_imgproc.morphologyEx(m, closed, opencv_imgproc.MORPH_CLOSE, kernel);
        }
        return new HoleFilling().apply(closed);
    }
}
