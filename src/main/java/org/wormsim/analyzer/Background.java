package org.wormsim.analyzer;

import org.bytedeco.javacpp.indexer.FloatIndexer;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Size;

/**
 * A robust level and spread of gray values: the median and 1.4826 × the median absolute deviation
 * (a robust standard deviation, Hampel 1974), read off a 256-bin histogram (OpenCV {@code calcHist}
 * of a {@code step}-fold nearest-neighbour subsample, OpenCV {@code resize}); OpenCV has no median
 * of an image, so the two ranks are taken here. {@link PolarityDetection} uses it on a whole frame,
 * {@link BackgroundMap} on the residuals around its map.
 *
 * @param median gray level, 0 … 255
 * @param sigma robust standard deviation, gray levels, ≥ 0
 */
public record Background(int median, double sigma) {
    /** Estimates the background of the 8-bit image {@code img} from a {@code step} × {@code step} subsample. */
    public static Background of(Mat img, int step) {
        return of(histogram(img, step));
    }

    /** The background of an image with this 256-bin histogram. */
    static Background of(float[] hist) {
        long n = 0;
        for (float v : hist) {
            n += (long) v;
        }
        int median = rank(hist, n / 2);
        float[] dev = new float[256];
        for (int v = 0; v < 256; v++) {
            dev[Math.abs(v - median)] += hist[v];
        }
        return new Background(median, 1.4826 * rank(dev, n / 2));
    }

    /** The 256-bin histogram of the 8-bit image {@code img}'s {@code step}-fold subsample. */
    static float[] histogram(Mat img, int step) {
        float[] hist = new float[256];
        try (Mat sub = new Mat(); Mat h = new Mat(); Mat all = new Mat();
                Size size = new Size((img.cols() + step - 1) / step, (img.rows() + step - 1) / step)) {
            Mat src = img;
            if (step > 1) {
                opencv_imgproc.resize(img, sub, size, 0, 0, opencv_imgproc.INTER_NEAREST);
                src = sub;
            }
            opencv_imgproc.calcHist(src, 1, new int[] {0}, all, h, 1, new int[] {256}, new float[] {0, 256});
            try (FloatIndexer ix = h.createIndexer()) {
                for (int v = 0; v < 256; v++) {
                    hist[v] = ix.get(v);
                }
            }
        }
        return hist;
    }

    private static int rank(float[] hist, long k) {
        long acc = 0;
        for (int v = 0; v < hist.length; v++) {
            acc += (long) hist[v];
            if (acc > k) {
                return v;
            }
        }
        return hist.length - 1;
    }
}
