package org.wormsim.analyzer;

/**
 * The field's gray level and noise: the median and 1.4826 × the median absolute deviation (a
 * robust standard deviation, Hampel 1974) of an image, estimated on every {@code step}-th pixel
 * of every {@code step}-th row. The analyzer estimates it on the whole ROI, so the threshold on a
 * small search window does not drift with the window's contents.
 *
 * @param median background gray level, 0 … 255
 * @param sigma robust noise standard deviation, gray levels, ≥ 0
 */
public record Background(int median, double sigma) {
    /** Estimates the background of {@code img} from a {@code step} × {@code step} subsample. */
    public static Background of(GrayImage img, int step) {
        int[] hist = new int[256];
        byte[] p = img.raw();
        int w = img.width();
        int n = 0;
        for (int y = 0; y < img.height(); y += step) {
            for (int x = 0; x < w; x += step) {
                hist[p[y * w + x] & 0xFF]++;
                n++;
            }
        }
        int median = rank(hist, n / 2);
        int[] dev = new int[256];
        for (int v = 0; v < 256; v++) {
            dev[Math.abs(v - median)] += hist[v];
        }
        return new Background(median, 1.4826 * rank(dev, n / 2));
    }

    /** The same field after {@link GrayImage#inverted()}. */
    public Background inverted() {
        return new Background(255 - median, sigma);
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
