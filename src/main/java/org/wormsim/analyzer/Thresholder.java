package org.wormsim.analyzer;

import java.util.List;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.base.Box;

/** Binarizes a gray image with a dark worm on a lighter field: set pixels (255) are worm candidates. */
public interface Thresholder {
    /**
     * @param image the 8-bit pixels to classify (may be a view into a larger Mat)
     * @param levels the field's local gray level at each pixel of {@code image} (32-bit float, same size),
     *     estimated on a larger area than {@code image} ({@link BackgroundMap})
     * @param sigma the field's noise around those levels, gray levels
     * @return a new 8-bit Mat of the same size, 255 for worm and 0 elsewhere; the caller closes it
     */
    Mat apply(Mat image, Mat levels, double sigma);

    /**
     * A field thresholded in parts: the whole field's result, 0 outside {@code areas}, which do
     * not meet or touch one another; closing it closes {@code out}.
     */
    record Sparse(Mat out, List<Box> areas) implements AutoCloseable {
        @Override
        public void close() {
            out.close();
        }
    }

    /**
     * As {@link #apply(Mat, Mat, double)} on the whole of {@code image} with its background map,
     * for a large field the worms cover little of: a rule may look only where anything is dark
     * ({@link LocalThreshold}); by default the whole field is one area.
     */
    default Sparse applySparse(Mat image, BackgroundMap background) {
        Box full = new Box(0, 0, image.cols(), image.rows());
        try (Mat levels = background.levels(full)) {
            return new Sparse(apply(image, levels, background.sigma()), List.of(full));
        }
    }

    /** Classifies {@code image} against its own background map. */
    default Mat apply(Mat image) {
        try (BackgroundMap bg = BackgroundMap.of(image, 1); Mat levels = bg.levels(new Box(0, 0, image.cols(),
                image.rows()))) {
            return apply(image, levels, bg.sigma());
        }
    }
}
