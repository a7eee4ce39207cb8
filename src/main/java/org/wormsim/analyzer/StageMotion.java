package org.wormsim.analyzer;

import org.bytedeco.javacpp.DoublePointer;
import org.bytedeco.javacpp.Pointer;
import org.bytedeco.javacpp.indexer.FloatIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatVector;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.video.MatImages;

/**
 * Background (stage) motion of a frame against a reference frame, by phase correlation (Kuglin &amp;
 * Hines 1975) on a reduced image. Each frame is reduced by an integer factor (area average) so that
 * its short side is about {@code reducedSidePx}, high-passed (minus its box mean over
 * {@value #BLUR} full-size px) so that the agar's texture, not uneven light, carries the signal, and
 * the worms' boxes, grown by {@code marginPx}, are set to 0; then its central part of a fast DFT
 * size (a product of 2s, 3s and 5s; the window is near 0 at the edges cut off), a Hanning window
 * and OpenCV's DFT give its spectrum. The reference's spectrum is kept, so a frame
 * costs one forward and one inverse DFT of the reduced size. The reference's own worm boxes are also
 * left out of the frame, where the last shift puts them.
 *
 * <p>Written by hand around OpenCV's DFT, not with {@code phaseCorrelate}: that one transforms both
 * images on every call, and its 5 × 5 weighted centroid of the peak is biased on reduced images.
 * Shifting a real agar frame by known sub-pixel amounts, its error was 1.0 px rms at ÷2, against
 * 0.09 px for the 3 × 3 centroid used here (docs/ANALYZER.md, "Stage motion").
 */
public final class StageMotion implements AutoCloseable {
    /** Side of the box filter of the high-pass at full size, px. */
    static final int BLUR = 15;
    private final int marginPx;
    private final int width;
    private final int height;
    private final int factor;
    private final Mat window = kept(new Mat());
    private final Mat work = kept(new Mat());
    private final Mat mean = kept(new Mat());
    private final Mat windowed = kept(new Mat());
    private final Mat cross = kept(new Mat());
    private final Mat corr = kept(new Mat());
    private final Mat magnitude = kept(new Mat());
    private final MatVector parts = kept(new MatVector(2));
    private final Size reduced;
    private final Size blur;
    private final Rect fast;
    private Mat referenceSpectrum;
    private Box[] referenceWorms = new Box[0];
    private double lastDx;
    private double lastDy;
    private boolean closed;

    /**
     * The shift of the background from the reference frame to a later one, px (x right, y down): a
     * point of the plate seen at p in the reference is at p + (dx, dy) in the later frame.
     *
     * @param dx shift along x, px
     * @param dy shift along y, px
     * @param response height of the correlation peak (3 × 3 sum), 0 … 1 (small: unreliable)
     */
    public record Shift(double dx, double dy, double response) {
    }

    /**
     * @param marginPx margin around the worms' boxes left out of the correlation, px, ≥ 0
     * @param reducedSidePx short side of the reduced image, px, ≥ 32 (frames smaller than that are not reduced)
     * @param width frame width, px
     * @param height frame height, px
     */
    public StageMotion(int marginPx, int reducedSidePx, int width, int height) {
        if (marginPx < 0) {
            throw new IllegalArgumentException("margin must be >= 0, got " + marginPx);
        }
        if (reducedSidePx < 32) {
            throw new IllegalArgumentException("reduced side must be >= 32 px, got " + reducedSidePx);
        }
        if (width < 8 || height < 8) {
            throw new IllegalArgumentException("frames of " + width + "x" + height + " are too small to correlate");
        }
        this.marginPx = marginPx;
        this.width = width;
        this.height = height;
        this.factor = Math.max(1, (int) Math.round(Math.min(width, height) / (double) reducedSidePx));
        this.reduced = kept(new Size(width / factor, height / factor));
        int b = Math.max(3, (BLUR / factor) | 1);
        this.blur = kept(new Size(b, b));
        int rows = fastSize(reduced.height());
        int cols = fastSize(reduced.width());
        this.fast = kept(new Rect((reduced.width() - cols) / 2, (reduced.height() - rows) / 2, cols, rows));
        try (Size s = new Size(cols, rows)) {
            opencv_imgproc.createHanningWindow(window, s, opencv_core.CV_32F);
        }
    }

    /** The largest length ≤ {@code n} whose DFT OpenCV does fastest (a product of 2s, 3s and 5s). */
    private static int fastSize(int n) {
        int k = n;
        while (k > 1 && opencv_core.getOptimalDFTSize(k) != k) {
            k--;
        }
        return k;
    }

    /** The integer factor by which frames are reduced before they are correlated. */
    public int factor() {
        return factor;
    }

    /** Width of the frames measured, px. */
    public int width() {
        return width;
    }

    /** Height of the frames measured, px. */
    public int height() {
        return height;
    }

    /** Makes {@code frame} the reference against which later frames are measured; {@code worms} are its worms' boxes. */
    public void reference(GrayImage frame, Box... worms) {
        Mat s = kept(spectrum(frame, worms));
        if (referenceSpectrum != null) {
            referenceSpectrum.releaseReference();
        }
        referenceSpectrum = s;
        referenceWorms = worms.clone();
        lastDx = 0;
        lastDy = 0;
    }

    /**
     * The shift of the background from the reference to {@code frame}, whose worms' boxes are {@code worms}.
     *
     * @throws IllegalStateException before {@link #reference}
     */
    public Shift from(GrayImage frame, Box... worms) {
        if (referenceSpectrum == null) {
            throw new IllegalStateException("no reference frame");
        }
        Box[] all = java.util.Arrays.copyOf(worms, worms.length + referenceWorms.length);
        int sx = (int) Math.round(lastDx);
        int sy = (int) Math.round(lastDy);
        for (int i = 0; i < referenceWorms.length; i++) {
            Box r = referenceWorms[i];
            all[worms.length + i] = r == null ? null : new Box(r.x() + sx, r.y() + sy, r.w(), r.h());
        }
        try (Mat s = spectrum(frame, all)) {
            Shift d = peak(s);
            lastDx = d.dx();
            lastDy = d.dy();
            return d;
        }
    }

    private Mat spectrum(GrayImage g, Box[] worms) {
        if (g.width() != width || g.height() != height) {
            throw new IllegalArgumentException("frame of " + g.width() + "x" + g.height() + ", expected " + width + "x" + height);
        }
        try (Mat m = MatImages.toMat(g)) {
            if (factor > 1) {
                // cut to a multiple of the factor, so that OpenCV takes its fast integer-scale path
                try (Mat r = new Mat(); Rect whole = new Rect(0, 0, reduced.width() * factor, reduced.height() * factor);
                        Mat exact = m.apply(whole)) {
                    opencv_imgproc.resize(exact, r, reduced, 0, 0, opencv_imgproc.INTER_AREA);
                    r.convertTo(work, opencv_core.CV_32F);
                }
            } else {
                m.convertTo(work, opencv_core.CV_32F);
            }
        }
        opencv_imgproc.blur(work, mean, blur);
        opencv_core.subtract(work, mean, work);
        for (Box w : worms) {
            if (w == null) {
                continue;
            }
            int x0 = Math.max(0, Math.floorDiv(w.x() - marginPx, factor));
            int y0 = Math.max(0, Math.floorDiv(w.y() - marginPx, factor));
            int x1 = Math.min(work.cols(), Math.floorDiv(w.right() + marginPx + factor - 1, factor));
            int y1 = Math.min(work.rows(), Math.floorDiv(w.bottom() + marginPx + factor - 1, factor));
            if (x1 > x0 && y1 > y0) {
                try (Rect r = new Rect(x0, y0, x1 - x0, y1 - y0); Scalar zero = new Scalar(0.0)) {
                    opencv_imgproc.rectangle(work, r, zero, opencv_imgproc.FILLED, opencv_imgproc.LINE_8, 0);
                }
            }
        }
        try (Mat centre = work.apply(fast)) {
            opencv_core.multiply(centre, window, windowed);
        }
        Mat spectrum = new Mat();
        opencv_core.dft(windowed, spectrum, opencv_core.DFT_COMPLEX_OUTPUT, 0);
        return spectrum;
    }

    /** The normalised cross-power spectrum's inverse and its peak, refined by the 3 × 3 centroid. */
    private Shift peak(Mat later) {
        opencv_core.mulSpectrums(later, referenceSpectrum, cross, 0, true);
        opencv_core.split(cross, parts);
        try (Mat re = parts.get(0); Mat im = parts.get(1)) {
            opencv_core.magnitude(re, im, magnitude);
            magnitude.convertTo(magnitude, -1, 1, 1e-12);
            opencv_core.divide(re, magnitude, re);
            opencv_core.divide(im, magnitude, im);
            opencv_core.merge(parts, cross);
        }
        opencv_core.idft(cross, corr, opencv_core.DFT_REAL_OUTPUT | opencv_core.DFT_SCALE, 0);
        try (DoublePointer max = new DoublePointer(1); Point at = new Point(); FloatIndexer c = corr.createIndexer()) {
            opencv_core.minMaxLoc(corr, null, max, null, at, null);
            int w = corr.cols();
            int h = corr.rows();
            double sum = 0;
            double sx = 0;
            double sy = 0;
            for (int j = -1; j <= 1; j++) {
                for (int i = -1; i <= 1; i++) {
                    double v = Math.max(0, c.get(Math.floorMod(at.y() + j, h), Math.floorMod(at.x() + i, w)));
                    sum += v;
                    sx += i * v;
                    sy += j * v;
                }
            }
            double x = at.x() + (sum > 0 ? sx / sum : 0);
            double y = at.y() + (sum > 0 ? sy / sum : 0);
            x = x > w / 2.0 ? x - w : x;
            y = y > h / 2.0 ? y - h : y;
            return new Shift(x * factor, y * factor, Math.min(1, sum));
        }
    }

    /** Keeps {@code p} past any JavaCPP scope it is made in (a frame's); {@link #close} releases it. */
    private static <P extends Pointer> P kept(P p) {
        p.retainReference();
        return p;
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        if (referenceSpectrum != null) {
            referenceSpectrum.releaseReference();
            referenceSpectrum = null;
        }
        for (Pointer p : new Pointer[] {window, work, mean, windowed, cross, corr, magnitude, parts, reduced, blur, fast}) {
            p.releaseReference();
        }
    }
}
