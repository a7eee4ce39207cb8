package org.wormsim.analyzer;

import org.bytedeco.javacpp.FloatPointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.Box;

/**
 * The field behind the worm: a smooth map of its gray level, and the noise around that map. Uneven
 * illumination (vignetting, a tilted lamp, a plate thicker on one side) changes the field's level
 * across the image far more than the sensor noise, so one global level would either miss the worm
 * where the field is dark or take dark field for worm. Built with OpenCV on a reduced copy:
 * <ol>
 * <li>the image is averaged down ({@code resize}, {@code INTER_AREA}) by an integer factor f so
 *     that its shorter side has at least {@value #SMALL_SIDE} px (f = 1 for small images, which are
 *     then smoothed with a Gaussian of σ = 1 px): the largest top-left part whose sides are
 *     multiples of f, so that each reduced pixel is the mean of f × f whole pixels (OpenCV's fast
 *     integer path; a fractional ratio costs 40 times as much at 2 MP); the last &lt; f columns and
 *     rows take the map's edge;</li>
 * <li>a morphological closing ({@code morphologyEx(MORPH_CLOSE)}) with a square a third of the
 *     reduced image's shorter side removes everything darker than its surroundings and narrower
 *     than that (the worm; the square is at least 5 px), leaving the upper envelope of the field (Sternberg's "rolling ball",
 *     1983, with a square); a Gaussian of a quarter of that size smooths the plateaus away;</li>
 * <li>on every {@code step}-th pixel of every {@code step}-th row the residual r = image − map is
 *     taken (the map enlarged to that subsample's size by {@code resize}, {@code INTER_LINEAR}); its median corrects the envelope's upward bias (added to the map), and 1.4826 × its
 *     median absolute deviation is the noise σ (Hampel 1974), which illumination no longer
 *     inflates.</li>
 * </ol>
 * {@link #levels} resamples the map bilinearly ({@code resize}) onto any window of the image.
 * Holds one small native Mat: close it.
 */
public final class BackgroundMap implements AutoCloseable {
    /** The reduced map's shorter side is at least this, px. */
    static final int SMALL_SIDE = 48;
    private final Mat small;
    /** Each map pixel is the mean of f × f image pixels. */
    private final int f;
    private final double offset;
    private final double sigma;

    private BackgroundMap(Mat small, int f, double offset, double sigma) {
        this.small = small;
        this.f = f;
        this.offset = offset;
        this.sigma = sigma;
    }

    /** The map of the 8-bit image {@code img}; the noise is estimated on a {@code step}-fold subsample. */
    public static BackgroundMap of(Mat img, int step) {
        int w = img.cols();
        int h = img.rows();
        int f = Math.max(1, Math.min(w, h) / SMALL_SIDE);
        int sw = w / f;
        int sh = h / f;
        int k = Math.max(5, Math.min(sw, sh) / 3) | 1;
        Mat small = new Mat();
        try (Mat reduced = new Mat(); Mat closed = new Mat(); Size size = new Size(sw, sh); Size ks = new Size(k, k);
                Point anchor = new Point(-1, -1); Size none = new Size(0, 0);
                Mat kernel = opencv_imgproc.getStructuringElement(opencv_imgproc.MORPH_RECT, ks, anchor)) {
            try (Rect part = new Rect(0, 0, sw * f, sh * f); Mat whole = new Mat(img, part)) {
                opencv_imgproc.resize(whole, reduced, size, 0, 0, opencv_imgproc.INTER_AREA);
            }
            if (f == 1) {
                opencv_imgproc.GaussianBlur(reduced, reduced, none, 1.0);
            }
            opencv_imgproc.morphologyEx(reduced, closed, opencv_imgproc.MORPH_CLOSE, kernel);
            closed.convertTo(small, opencv_core.CV_32F);
            opencv_imgproc.GaussianBlur(small, small, none, k / 4.0, k / 4.0, opencv_core.BORDER_REPLICATE, opencv_core.ALGO_HINT_DEFAULT);
        }
        float[] hist = residualHistogram(img, small, step);
        Background r = Background.of(hist);
        return new BackgroundMap(small, f, (r.median() - RESIDUAL_ZERO) / RESIDUAL_BINS,
                r.sigma() / RESIDUAL_BINS);
    }

    /**
     * Residuals r are binned as {@value #RESIDUAL_BINS} r + {@value #RESIDUAL_ZERO}, clamped to 0 … 255: quarter
     * gray levels, and residuals beyond ±32 levels (the worm, dirt) pile up at the ends, which leaves
     * the median and the median absolute deviation of the field unchanged.
     */
    private static final int RESIDUAL_ZERO = 128;
    private static final double RESIDUAL_BINS = 4;

    private static float[] residualHistogram(Mat img, Mat small, int step) {
        int w = (img.cols() + step - 1) / step;
        int h = (img.rows() + step - 1) / step;
        try (Mat sub = new Mat(); Mat subF = new Mat(); Mat level = new Mat(); Mat r = new Mat(); Mat r8 = new Mat();
                Size size = new Size(w, h)) {
            opencv_imgproc.resize(img, sub, size, 0, 0, opencv_imgproc.INTER_NEAREST);
            sub.convertTo(subF, opencv_core.CV_32F);
            opencv_imgproc.resize(small, level, size, 0, 0, opencv_imgproc.INTER_LINEAR);
            opencv_core.subtract(subF, level, r);
            r.convertTo(r8, opencv_core.CV_8U, RESIDUAL_BINS, RESIDUAL_ZERO);
            return Background.histogram(r8, 1);
        }
    }

    /** The reduced map's value at map pixel (i, j), before the median correction; for tests. */
    double mapAt(int i, int j) {
        try (org.bytedeco.javacpp.indexer.FloatIndexer ix = small.createIndexer()) {
            return ix.get(j, i);
        }
    }

    /** The reduction factor f. */
    int factor() {
        return f;
    }

    /** The median correction added to the map, gray levels. */
    double offset() {
        return offset;
    }

    /** Noise σ of the field around the map, gray levels. */
    public double sigma() {
        return sigma;
    }

    /**
     * The field's level at every pixel of {@code window} (image coordinates): a new 32-bit float Mat
     * of the window's size; the caller closes it. Bilinear samples of the map at image x ↦ map
     * (x + ½)/f − ½, clamped to the map's edge: the part of the map under the window, one map pixel
     * wider on each side, enlarged f times by {@code resize} ({@code INTER_LINEAR}, whose pixel
     * centres follow that same rule), then cut to the window; its part beyond the map's last
     * whole block (the last &lt; f columns and rows) repeats the enlarged part's edge, where the
     * clamped samples are constant already.
     */
    public Mat levels(Box window) {
        int ax = Math.max(0, window.x() / f - 1);
        int ay = Math.max(0, window.y() / f - 1);
        int bx = Math.min(small.cols() - 1, (window.right() - 1) / f + 1);
        int by = Math.min(small.rows() - 1, (window.bottom() - 1) / f + 1);
        int ew = (bx - ax + 1) * f;
        int eh = (by - ay + 1) * f;
        int cx = Math.min(window.x() - ax * f, ew - 1);
        int cy = Math.min(window.y() - ay * f, eh - 1);
        int vw = Math.min(window.w(), ew - cx);
        int vh = Math.min(window.h(), eh - cy);
        Mat out = new Mat();
        try (Rect part = new Rect(ax, ay, bx - ax + 1, by - ay + 1); Mat under = new Mat(small, part);
                Mat enlarged = new Mat(); Size size = new Size(ew, eh); Rect cut = new Rect(cx, cy, vw, vh)) {
            opencv_imgproc.resize(under, enlarged, size, 0, 0, opencv_imgproc.INTER_LINEAR);
            try (Mat view = new Mat(enlarged, cut)) {
                if (vw == window.w() && vh == window.h()) {
                    view.convertTo(out, -1, 1, offset);
                } else {
                    try (Mat v = new Mat()) {
                        view.convertTo(v, -1, 1, offset);
                        opencv_core.copyMakeBorder(v, out, 0, window.h() - vh, 0, window.w() - vw,
                                opencv_core.BORDER_REPLICATE);
                    }
                }
            }
        }
        return out;
    }

    /**
     * The mean of {@link #levels}{@code (window)}, without making them: levels are bilinear in the
     * map, so their sum is Σ M[j][i]·cx[i]·cy[j], with cx[i] the sum over the window's columns of map
     * column i's weights (OpenCV's own, read by enlarging the identity as {@link #levels} enlarges
     * the map, the replicated edge included) and cy likewise for rows.
     */
    public double meanLevel(Box window) {
        int ax = Math.max(0, window.x() / f - 1);
        int ay = Math.max(0, window.y() / f - 1);
        int bx = Math.min(small.cols() - 1, (window.right() - 1) / f + 1);
        int by = Math.min(small.rows() - 1, (window.bottom() - 1) / f + 1);
        double[] cx = weightSums(bx - ax + 1, Math.min(window.x() - ax * f, (bx - ax + 1) * f - 1), window.w());
        double[] cy = weightSums(by - ay + 1, Math.min(window.y() - ay * f, (by - ay + 1) * f - 1), window.h());
        float[] m = new float[small.cols() * small.rows()];
        try (FloatPointer p = new FloatPointer(small.data())) {
            p.get(m);
        }
        double sum = 0;
        for (int j = 0; j < cy.length; j++) {
            for (int i = 0; i < cx.length; i++) {
                sum += m[(ay + j) * small.cols() + ax + i] * cx[i] * cy[j];
            }
        }
        return sum / ((double) window.w() * window.h()) + offset;
    }

    /**
     * For n map pixels enlarged f times and cut from {@code from} for {@code len} pixels (the rest
     * beyond the enlarged part repeating its last pixel): each map pixel's weights summed over them.
     */
    private double[] weightSums(int n, int from, int len) {
        int e = n * f;
        int v = Math.min(len, e - from);
        double[] sums = new double[n];
        try (Mat eye = Mat.eye(n, n, opencv_core.CV_32F).asMat(); Mat big = new Mat(); Size size = new Size(e, n)) {
            opencv_imgproc.resize(eye, big, size, 0, 0, opencv_imgproc.INTER_LINEAR);
            float[] w = new float[e * n];
            try (FloatPointer p = new FloatPointer(big.data())) {
                p.get(w);
            }
            for (int i = 0; i < n; i++) {
                double s = 0;
                for (int x = from; x < from + v; x++) {
                    s += w[i * e + x];
                }
                sums[i] = s + (len - v) * (double) w[i * e + from + v - 1];
            }
        }
        return sums;
    }

    /**
     * The field's level at {@code size}, a reduction of the image (32-bit float, new; the caller
     * closes it): the map resized there ({@code INTER_LINEAR}), for a coarse look at a large field.
     */
    public Mat levelsReduced(Size size) {
        Mat out = new Mat();
        try (Mat r = new Mat()) {
            opencv_imgproc.resize(small, r, size, 0, 0, opencv_imgproc.INTER_LINEAR);
            r.convertTo(out, -1, 1, offset);
        }
        return out;
    }

    @Override
    public void close() {
        small.close();
    }
}
