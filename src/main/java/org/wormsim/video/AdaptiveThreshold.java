package org.wormsim.video;

import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.Background;
import org.wormsim.analyzer.BinaryImage;
import org.wormsim.analyzer.GrayImage;
import org.wormsim.analyzer.Thresholder;

/**
 * OpenCV's {@code adaptiveThreshold} (mean of a blockSize × blockSize neighbourhood, inverted
 * binary): a pixel is worm when it is more than {@code offset} gray levels darker than that mean.
 * The background estimate is not used: the block mean is its local background.
 * Stateless apart from its settings; each call allocates its own Mats.
 */
public final class AdaptiveThreshold implements Thresholder {
    private final AnalyzerConfig.Adaptive settings;

    public AdaptiveThreshold(AnalyzerConfig.Adaptive settings) {
        this.settings = settings;
    }

    @Override
    public BinaryImage apply(GrayImage image, Background background) {
        try (Mat src = Mats.fromGray(image); Mat dst = new Mat()) {
            opencv_imgproc.adaptiveThreshold(src, dst, 255, opencv_imgproc.ADAPTIVE_THRESH_MEAN_C,
                    opencv_imgproc.THRESH_BINARY_INV, settings.blockSize(), settings.offset());
            return Mats.toBinary(dst);
        }
    }
}
