package org.wormsim.analyzer;

import java.util.List;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.Bounds;
import org.wormsim.base.Box;

/**
 * The 3×3 local rule of docs/ANALYZER.md, after the original WormAnalyzer: a pixel is worm when its 3×3
 * neighbourhood is darker than the estimated background, or when the neighbourhood's intensity
 * standard deviation is high compared with the image's noise level while its mean lies below the
 * background (an edge on the dark side). The background level B at each pixel and the noise σ come
 * from {@link BackgroundMap}, σ floored at {@code minNoise}.
 * Formally, with m, s the mean and standard deviation of the 3×3 neighbourhood:
 * worm ⇔ m &lt; B − max(darkSigmas·σ, minDarkContrast·C) ∨ (s &gt; edgeSigmas·σ ∧ m &lt; B), where C is
 * the window's contrast, the mean of B minus the darkest m (the worm's body when there is one): a
 * faint dark structure of the agar, such as the track a worm leaves (Broekmans clip: 60–100 gray
 * levels below a field of 218, the body 180 below), passes a noise-based limit once the noise is
 * measured without the illumination's unevenness, and would join the tail; a fraction of the
 * worm's own contrast keeps it out.
 * On OpenCV: m and the mean of v² by {@code boxFilter} / {@code sqrBoxFilter} (32-bit float; pixels
 * beyond the image's edge repeat the edge, a view into a larger image sees its true neighbours),
 * s² = mean(v²) − m², the three comparisons by {@code compare} and combined bitwise.
 */
public final class LocalThreshold implements Thresholder {
    /**
     * @param darkSigmas how many noise σ below the background a neighbourhood mean must lie, &gt; 0
     * @param edgeSigmas neighbourhood standard deviation, in noise σ, that marks an edge, &gt; 0
     * @param minNoise floor of the noise estimate, gray levels, &gt; 0
     * @param minDarkContrast fraction of the window's contrast a neighbourhood mean must lie below
     *     the background for the dark term, in [0, 1)
     */
    public record Settings(double darkSigmas, double edgeSigmas, double minNoise, double minDarkContrast) {
        public Settings {
            Bounds.check("darkSigmas", darkSigmas, 0.1, 100, "noise standard deviations");
            Bounds.check("edgeSigmas", edgeSigmas, 0.1, 100, "noise standard deviations");
            Bounds.check("minNoise", minNoise, 0.01, 255, "gray levels of an 8-bit image");
            Bounds.fraction("minDarkContrast", minDarkContrast, "a fraction of the window's contrast");
        }

        public Settings withDarkSigmas(double k) {
            return new Settings(k, edgeSigmas, minNoise, minDarkContrast);
        }

        public Settings withEdgeSigmas(double k) {
            return new Settings(darkSigmas, k, minNoise, minDarkContrast);
        }
    }

    /** Margin of a dark area beyond its dark blocks: a pale rim, the 3×3 neighbourhoods and the opening, px. */
    static final int SPARSE_MARGIN_PX = 2 * DarkAreas.FACTOR + 2;

    private final Settings settings;
    private final Mat mean = kept();
    private final Mat sq = kept();
    private final Mat m2 = kept();
    private final Mat dark = kept();
    private final Mat isDark = kept();
    private final Mat isEdge = kept();
    private final Mat isBelow = kept();

    public LocalThreshold(Settings settings) {
        this.settings = settings;
    }

    /**
     * A work image kept from call to call (its buffer is reused while the size stays, so a large
     * frame does not cost fresh pages every time), outliving any JavaCPP scope it was made in.
     */
    private static Mat kept() {
        Mat m = new Mat();
        m.retainReference();
        return m;
    }

    /** Not thread-safe: its work images are reused from call to call (one instance per analysing thread). */
    @Override
    public Mat apply(Mat img, Mat levels, double noise) {
        double contrast = opencv_core.mean(levels).get(0) - darkestMean(img);
        Mat out = new Mat(img.rows(), img.cols(), opencv_core.CV_8UC1);
        applyInto(img, levels, noise, contrast, out);
        return out;
    }

    /**
     * The rule in the dark areas of the field only ({@link DarkAreas}), 0 elsewhere, each area's
     * levels taken from the map for it alone; C is the field's mean level minus the darkest
     * neighbourhood mean in those areas. Within each area it equals {@link #apply} on the whole
     * field (the filters of a view see its true neighbours, and the map's levels are the same
     * samples), up to the mean level's rounding ({@link BackgroundMap#meanLevel}) and unless the
     * field's darkest neighbourhood lies outside them.
     */
    @Override
    public Sparse applySparse(Mat img, BackgroundMap background) {
        return applyIn(img, background, darkAreas(img, background));
    }

    /** The dark areas of {@code img} that {@link #applySparse} looks at; thread-safe (it uses no work image). */
    DarkAreas.Found darkAreas(Mat img, BackgroundMap background) {
        double sigma = Math.max(settings.minNoise(), background.sigma());
        return new DarkAreas(settings.darkSigmas(), SPARSE_MARGIN_PX).apply(img, background, sigma);
    }

    /** {@link #applySparse} in dark areas found before ({@link #darkAreas}). */
    Sparse applyIn(Mat img, BackgroundMap background, DarkAreas.Found found) {
        Mat out = new Mat(img.rows(), img.cols(), opencv_core.CV_8UC1, new Scalar(0.0));
        if (found.areas().isEmpty()) {
            return new Sparse(out, List.of());
        }
        double darkest = Double.POSITIVE_INFINITY;
        for (Box b : found.areas()) {
            try (Rect r = new Rect(b.x(), b.y(), b.w(), b.h()); Mat v = new Mat(img, r)) {
                darkest = Math.min(darkest, darkestMean(v));
            }
        }
        double contrast = found.meanLevel() - darkest;
        for (Box b : found.areas()) {
            try (Rect r = new Rect(b.x(), b.y(), b.w(), b.h()); Mat v = new Mat(img, r); Mat l = background.levels(b);
                    Mat o = new Mat(out, r)) {
                applyInto(v, l, background.sigma(), contrast, o);
            }
        }
        return new Sparse(out, found.areas());
    }

    /** The darkest 3×3 neighbourhood mean of {@code img}, gray levels (C's second term). */
    double darkestMean(Mat img) {
        try (Size k = new Size(3, 3); Point anchor = new Point(-1, -1)) {
            opencv_imgproc.boxFilter(img, mean, opencv_core.CV_32F, k, anchor, true, opencv_core.BORDER_REPLICATE);
        }
        double[] darkest = new double[1];
        opencv_core.minMaxLoc(mean, darkest, null, null, null, null);
        return darkest[0];
    }

    /**
     * The rule with the contrast C given (measured on a larger area than {@code img}, e.g. the whole
     * field of which {@code img} is a piece), written into {@code out} (8-bit, {@code img}'s size;
     * may be a view).
     */
    void applyInto(Mat img, Mat levels, double noise, double contrast, Mat out) {
        double sigma = Math.max(settings.minNoise(), noise);
        double edgeVar = Math.pow(settings.edgeSigmas() * sigma, 2);
        try (Size k = new Size(3, 3); Point anchor = new Point(-1, -1)) {
            opencv_imgproc.boxFilter(img, mean, opencv_core.CV_32F, k, anchor, true, opencv_core.BORDER_REPLICATE);
            levels.convertTo(dark, -1, 1, -Math.max(settings.darkSigmas() * sigma, settings.minDarkContrast() * contrast));
            opencv_imgproc.sqrBoxFilter(img, sq, opencv_core.CV_32F, k, anchor, true, opencv_core.BORDER_REPLICATE);
            opencv_core.multiply(mean, mean, m2);
            opencv_core.subtract(sq, m2, sq);
            opencv_core.compare(mean, dark, isDark, opencv_core.CMP_LT);
            opencv_imgproc.threshold(sq, m2, edgeVar, 255, opencv_imgproc.THRESH_BINARY);
            m2.convertTo(isEdge, opencv_core.CV_8U);
            opencv_core.compare(mean, levels, isBelow, opencv_core.CMP_LT);
            opencv_core.bitwise_and(isEdge, isBelow, isEdge);
            opencv_core.bitwise_or(isDark, isEdge, out);
        }
    }
}
