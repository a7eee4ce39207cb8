package org.wormsim.analyzer;

import org.bytedeco.opencv.opencv_core.Mat;

/**
 * Decides whether the worm is darker or lighter than its field: counts the pixels more than
 * {@value #SIGMAS} robust standard deviations ({@link Background}, floored at 2 gray levels) below
 * and above the median; the worm is on the side with more such outliers.
 */
public final class PolarityDetection {
    static final double SIGMAS = 5;

    /** True when the worm in the 8-bit image {@code img} looks lighter than the field (as on a masked, black background). */
    public boolean apply(Mat img) {
        float[] hist = Background.histogram(img, 1);
        Background field = Background.of(hist);
        int median = field.median();
        double sigma = Math.max(2, field.sigma());
        double dark = 0;
        double light = 0;
        for (int v = 0; v < 256; v++) {
            if (v < median - SIGMAS * sigma) {
                dark += hist[v];
            } else if (v > median + SIGMAS * sigma) {
                light += hist[v];
            }
        }
        return light > dark;
    }
}
