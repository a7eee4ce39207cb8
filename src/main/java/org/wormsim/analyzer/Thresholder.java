package org.wormsim.analyzer;

import org.bytedeco.opencv.opencv_core.Mat;

/** Binarizes a gray image with a dark worm on a lighter field: set pixels (255) are worm candidates. */
public interface Thresholder {
    /**
     * @param image the 8-bit pixels to classify (may be a view into a larger Mat)
     * @param background the field's level and noise, estimated on a larger area than {@code image}
     * @return a new 8-bit Mat of the same size, 255 for worm and 0 elsewhere; the caller closes it
     */
    Mat apply(Mat image, Background background);

    /** Classifies {@code image} with its own background estimate. */
    default Mat apply(Mat image) {
        return apply(image, Background.of(image, 1));
    }
}
