package org.wormsim.analyzer;

/** Binarizes a gray image with a dark worm on a lighter field: set pixels are worm candidates. */
@FunctionalInterface
public interface Thresholder {
    BinaryImage apply(GrayImage image);
}
