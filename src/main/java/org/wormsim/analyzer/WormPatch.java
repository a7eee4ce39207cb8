package org.wormsim.analyzer;

import org.bytedeco.javacpp.FloatPointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.video.MatImages;

/**
 * The worm's bounding box as Java arrays, for the stages written here that step along the body in
 * sub-pixel positions (end extension, width profile): the filled mask, the mask smoothed by a
 * Gaussian of σ = {@value #SMOOTH_SIGMA} px (its 0.5 level is the mask's boundary without the
 * pixel staircase), the distance of each mask pixel to the background (OpenCV
 * {@code distanceTransform}, Euclidean, 5×5 mask: the local half-width on the centre line), the
 * gray image (dark worm) and the field's level behind it. Coordinates are pixel centres at
 * integers; samples between them are bilinear, outside the box they repeat its edge (the box has
 * at least one background pixel around the worm, see {@link FrameAnalyzer}).
 */
final class WormPatch {
    static final double SMOOTH_SIGMA = 0.8;
    /** How far short of the distance to the background {@link #chord}'s boundary walk starts, px. */
    static final double CLEAR_MARGIN_PX = 3;
    private final int w;
    private final int h;
    private final boolean[] mask;
    private final float[] coverage;
    private final float[] distance;
    private final float[] gray;
    private final float[] level;

    private WormPatch(int w, int h, boolean[] mask, float[] coverage, float[] distance, float[] gray, float[] level) {
        this.w = w;
        this.h = h;
        this.mask = mask;
        this.coverage = coverage;
        this.distance = distance;
        this.gray = gray;
        this.level = level;
    }

    /**
     * @param filled the worm, 8-bit, nonzero set
     * @param image the gray pixels of the same box (the worm dark)
     * @param levels the field's level at each pixel of the box, 32-bit float
     */
    static WormPatch of(Mat filled, Mat image, Mat levels) {
        int w = filled.cols();
        int h = filled.rows();
        try (Mat f = new Mat(); Mat smooth = new Mat(); Mat dt = new Mat(); Mat g = new Mat(); Size none = new Size(0, 0)) {
            filled.convertTo(f, opencv_core.CV_32F, 1 / 255.0, 0);
            opencv_imgproc.GaussianBlur(f, smooth, none, SMOOTH_SIGMA, SMOOTH_SIGMA, opencv_core.BORDER_CONSTANT,
                    opencv_core.ALGO_HINT_DEFAULT);
            opencv_imgproc.distanceTransform(filled, dt, opencv_imgproc.DIST_L2, 5);
            image.convertTo(g, opencv_core.CV_32F);
            byte[] m = MatImages.bytes(filled);
            boolean[] set = new boolean[m.length];
            for (int i = 0; i < m.length; i++) {
                set[i] = m[i] != 0;
            }
            return new WormPatch(w, h, set, floats(smooth), floats(dt), floats(g), floats(levels));
        }
    }

    private static float[] floats(Mat m) {
        int rows = m.rows();
        int cols = m.cols();
        float[] out = new float[rows * cols];
        try (Mat c = m.isContinuous() ? null : m.clone(); FloatPointer p = new FloatPointer((c == null ? m : c).data())) {
            p.get(out);
        }
        return out;
    }

    int width() {
        return w;
    }

    int height() {
        return h;
    }

    /** Whether the pixel nearest (x, y) is worm; false outside the box. */
    boolean inside(double x, double y) {
        int ix = (int) Math.round(x);
        int iy = (int) Math.round(y);
        return ix >= 0 && iy >= 0 && ix < w && iy < h && mask[iy * w + ix];
    }

    /** The smoothed mask at (x, y), 0 … 1; 0.5 on the mask's boundary. */
    double coverage(double x, double y) {
        return sample(coverage, x, y);
    }

    /** Distance to the background at (x, y), px: the half-width where (x, y) is on the centre line. */
    double halfWidth(double x, double y) {
        return sample(distance, x, y);
    }

    /** Gray level at (x, y). */
    double gray(double x, double y) {
        return sample(gray, x, y);
    }

    /** The field's level at (x, y). */
    double level(double x, double y) {
        return sample(level, x, y);
    }

    /**
     * The chord across the body through (x, y) along the unit normal (nx, ny): {midpoint x, y, its
     * length}. Each end is first the mask's boundary (the smoothed mask's 0.5 level), then refined
     * to the body's edge: where the gray level, walked inward from 2 px outside, first falls below
     * halfway between the body's darkest level on the chord (sampled every pixel) and the field's level there
     * (sub-pixel, by linear interpolation of bilinear samples 0.1 px apart; the mask's boundary
     * when there is no such crossing within 2 px inside). Null when either boundary is not found
     * within {@code reach} px.
     */
    double[] chord(double x, double y, double nx, double ny, double reach) {
        double start = Math.max(0, Math.floor(4 * (halfWidth(x, y) - CLEAR_MARGIN_PX)) / 4);
        double a = boundary(x, y, nx, ny, reach, start);
        double b = boundary(x, y, -nx, -ny, reach, start);
        if (Double.isNaN(a) || Double.isNaN(b)) {
            return null;
        }
        double body = Double.MAX_VALUE;
        for (double t = -b; t <= a; t += 1) {
            body = Math.min(body, gray(x + t * nx, y + t * ny));
        }
        a = edge(x, y, nx, ny, a, body);
        b = edge(x, y, -nx, -ny, b, body);
        double off = (a - b) / 2;
        return new double[] {x + off * nx, y + off * ny, a + b};
    }

    /**
     * The body's edge along (ux, uy) near the mask's boundary {@code at} px from (x, y): where the
     * gray level, walked inward from 2 px outside in steps of 0.1 px, first falls below halfway
     * between the body's level {@code body} and the field's; {@code at} itself when there is no
     * such crossing within 2 px inside. Walking inward finds the outer edge of a dark rim even when
     * the body's core is light. The walk looks at every {@value #COARSE}th sample first and
     * takes the 0.1 px samples only within the half pixel where the level falls through halfway (a
     * fall and rise again within half a pixel of bilinear samples is not looked for).
     */
    private double edge(double x, double y, double ux, double uy, double at, double body) {
        double field = level(x + (at + 2) * ux, y + (at + 2) * uy);
        if (!(field - body > 0)) {
            return at;
        }
        double half = (body + field) / 2;
        double prev = gray(x + (at + 2) * ux, y + (at + 2) * uy);
        for (int k = COARSE; k <= EDGE_SAMPLES; k += COARSE) {
            double t = at + 2 - 0.1 * k;
            double v = gray(x + t * ux, y + t * uy);
            if (prev >= half && v < half) {
                for (int j = k - COARSE + 1; j <= k; j++) {
                    double tj = at + 2 - 0.1 * j;
                    double vj = j == k ? v : gray(x + tj * ux, y + tj * uy);
                    if (prev >= half && vj < half) {
                        return tj + 0.1 * (prev - half) / (prev - vj);
                    }
                    prev = vj;
                }
            }
            prev = v;
        }
        return at;
    }

    /** Fine steps per coarse step of the walks in {@link #edge}. */
    private static final int COARSE = 5;
    /** 0.1 px samples of {@link #edge}'s walk, from 1.9 px outside to 2 px inside. */
    private static final int EDGE_SAMPLES = 40;

    /** Distance from (x, y) along (ux, uy) to where the smoothed mask falls below 0.5, or NaN within reach. */
    double boundary(double x, double y, double ux, double uy, double reach) {
        return boundary(x, y, ux, uy, reach, 0);
    }

    /**
     * {@link #boundary(double, double, double, double, double)} walked from {@code start} (a
     * multiple of the 0.25 px step) instead of 0: the same answer when the smoothed mask is above
     * 0.5 all the way to {@code start}, which {@link #chord} ensures by starting
     * {@value #CLEAR_MARGIN_PX} px short of the distance to the background (the interpolated
     * distance transform is within 1 px of the true distance; 1.5 px inside the mask's edge the
     * σ = 0.8 px smoothed mask is still above 0.5). Every second 0.25 px sample is looked at first,
     * the one between only where the mask has fallen below 0.5 (the σ = 0.8 px smoothed mask does
     * not dip below 0.5 and rise again within half a pixel).
     */
    private double boundary(double x, double y, double ux, double uy, double reach, double start) {
        double prev = coverage(x + start * ux, y + start * uy);
        int last = (int) Math.floor((reach - start) / 0.25 + 1e-9);
        while (start + 0.25 * last > reach) {
            last--;
        }
        for (int k = 1; k <= last; k += 2) {
            double far = Double.NaN;
            if (k < last) {
                double t = start + 0.25 * (k + 1);
                far = coverage(x + t * ux, y + t * uy);
                if (far >= 0.5) {
                    prev = far;
                    continue;
                }
            }
            double t = start + 0.25 * k;
            double v = coverage(x + t * ux, y + t * uy);
            if (v < 0.5) {
                return t - 0.25 + 0.25 * (prev - 0.5) / (prev - v);
            }
            if (k < last) {
                return t + 0.25 * (v - 0.5) / (v - far);
            }
        }
        return Double.NaN;
    }

    private double sample(float[] a, double x, double y) {
        double cx = x < 0 ? 0 : x > w - 1 ? w - 1 : x;
        double cy = y < 0 ? 0 : y > h - 1 ? h - 1 : y;
        int x0 = (int) cx;
        int y0 = (int) cy;
        int x1 = Math.min(w - 1, x0 + 1);
        int y1 = Math.min(h - 1, y0 + 1);
        double fx = cx - x0;
        double fy = cy - y0;
        double top = a[y0 * w + x0] * (1 - fx) + a[y0 * w + x1] * fx;
        double bottom = a[y1 * w + x0] * (1 - fx) + a[y1 * w + x1] * fx;
        return top * (1 - fy) + bottom * fy;
    }
}
