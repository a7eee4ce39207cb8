package org.wormsim.analyzer;

/** Binarizes a gray image with a dark worm on a lighter field: set pixels are worm candidates. */
public interface Thresholder {
    /**
     * @param image the pixels to classify
     * @param background the field's level and noise, estimated on a larger area than {@code image}
     */
    BinaryImage apply(GrayImage image, Background background);

    /** Classifies {@code image} with its own background estimate. */
    default BinaryImage apply(GrayImage image) {
        return apply(image, Background.of(image, 1));
    }
}
