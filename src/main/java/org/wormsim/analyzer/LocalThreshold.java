package org.wormsim.analyzer;

import org.wormsim.base.Bounds;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatExpr;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.ConfigException;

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
            if (!(minDarkContrast >= 0 && minDarkContrast < 1)) {
                throw new ConfigException("minDarkContrast", "must be in [0, 1), got " + minDarkContrast);
            }
        }

        public Settings withDarkSigmas(double k) {
            return new Settings(k, edgeSigmas, minNoise, minDarkContrast);
        }

        public Settings withEdgeSigmas(double k) {
            return new Settings(darkSigmas, k, minNoise, minDarkContrast);
        }
    }

    private final Settings settings;

    public LocalThreshold(Settings settings) {
        this.settings = settings;
    }

    @Override
    public Mat apply(Mat img, Mat levels, double noise) {
        double sigma = Math.max(settings.minNoise(), noise);
        double edgeVar = Math.pow(settings.edgeSigmas() * sigma, 2);
        Mat out = new Mat();
        try (Mat mean = new Mat(); Mat sq = new Mat(); Mat m2 = new Mat(); Mat dark = new Mat(); Size k = new Size(3, 3);
                Point anchor = new Point(-1, -1)) {
            opencv_imgproc.boxFilter(img, mean, opencv_core.CV_32F, k, anchor, true, opencv_core.BORDER_REPLICATE);
            double[] darkest = new double[1];
            opencv_core.minMaxLoc(mean, darkest, null, null, null, null);
            double contrast = opencv_core.mean(levels).get(0) - darkest[0];
            levels.convertTo(dark, -1, 1, -Math.max(settings.darkSigmas() * sigma, settings.minDarkContrast() * contrast));
            opencv_imgproc.sqrBoxFilter(img, sq, opencv_core.CV_32F, k, anchor, true, opencv_core.BORDER_REPLICATE);
            opencv_core.multiply(mean, mean, m2);
            opencv_core.subtract(sq, m2, sq);
            try (MatExpr darkE = opencv_core.lessThan(mean, dark); MatExpr edgeE = opencv_core.greaterThan(sq, edgeVar);
                    MatExpr belowE = opencv_core.lessThan(mean, levels); Mat isDark = darkE.asMat();
                    Mat isEdge = edgeE.asMat(); Mat isBelow = belowE.asMat()) {
                opencv_core.bitwise_and(isEdge, isBelow, isEdge);
                opencv_core.bitwise_or(isDark, isEdge, out);
            }
        }
        return out;
    }
}
