package org.wormsim.analyzer;

/**
 * Decides whether the worm is darker or lighter than its field: counts the pixels more than
 * {@value #SIGMAS} robust standard deviations ({@link Background}, floored at 2 gray levels) below
 * and above the median; the worm is on the side with more such outliers.
 */
public final class PolarityDetection {
    static final double SIGMAS = 5;

    /** True when the worm looks lighter than the field (as on a masked, black background). */
    public boolean apply(GrayImage img) {
        int[] hist = new int[256];
        for (int y = 0; y < img.height(); y++) {
            for (int x = 0; x < img.width(); x++) {
                hist[img.get(x, y)]++;
            }
        }
        Background field = Background.of(img, 1);
        int median = field.median();
        double sigma = Math.max(2, field.sigma());
        long dark = 0;
        long light = 0;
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
