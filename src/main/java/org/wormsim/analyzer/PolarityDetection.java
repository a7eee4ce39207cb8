package org.wormsim.analyzer;

/**
 * Decides whether the worm is darker or lighter than its field: counts the pixels more than
 * {@value #SIGMAS} robust standard deviations (1.4826 × median absolute deviation, floored at 2
 * gray levels) below and above the median; the worm is on the side with more such outliers.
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
        int n = img.width() * img.height();
        int median = rank(hist, n / 2);
        int[] dev = new int[256];
        for (int v = 0; v < 256; v++) {
            dev[Math.abs(v - median)] += hist[v];
        }
        double sigma = Math.max(2, 1.4826 * rank(dev, n / 2));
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

    private static int rank(int[] hist, int k) {
        int acc = 0;
        for (int v = 0; v < hist.length; v++) {
            acc += hist[v];
            if (acc > k) {
                return v;
            }
        }
        return hist.length - 1;
    }
}
