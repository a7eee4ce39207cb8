package org.wormsim.analyzer;

import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;

/**
 * OpenCV's {@code adaptiveThreshold} (mean of a blockSize × blockSize neighbourhood, inverted
 * binary): a pixel is worm when it is more than {@code offset} gray levels darker than that mean.
 * The background map is not used: the block mean is its local background.
 */
public final class AdaptiveThreshold implements Thresholder {
    private final AnalyzerConfig.Adaptive settings;

    public AdaptiveThreshold(AnalyzerConfig.Adaptive settings) {
        this.settings = settings;
    }

    @Override
    public Mat apply(Mat image, Mat levels, double sigma) {
        Mat dst = new Mat();
        opencv_imgproc.adaptiveThreshold(image, dst, 255, opencv_imgproc.ADAPTIVE_THRESH_MEAN_C,
                opencv_imgproc.THRESH_BINARY_INV, settings.blockSize(), settings.offset());
        return dst;
    }
}
