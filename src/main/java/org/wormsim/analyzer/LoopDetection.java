package org.wormsim.analyzer;

import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;

/**
 * Tells a coiled worm (its body encloses a patch of agar) from a worm whose bright core or noise
 * left small holes: a hole counts as enclosed agar when some hole pixel lies at least
 * {@code minHoleRadiusPx} steps (chessboard distance, OpenCV {@code distanceTransform(DIST_C)})
 * from every worm pixel.
 */
public final class LoopDetection {
    /** @param minHoleRadiusPx inscribed radius of a hole that makes a loop, px, ≥ 1 */
    public record Settings(int minHoleRadiusPx) {
        public Settings {
            if (minHoleRadiusPx < 1) {
                throw new org.wormsim.model.ConfigException("minHoleRadiusPx", "must be >= 1, got " + minHoleRadiusPx);
            }
        }
    }

    private final Settings settings;

    public LoopDetection(Settings settings) {
        this.settings = settings;
    }

    /** True when {@code filled} (the worm with holes filled) has a hole in {@code worm} that is a loop. */
    public boolean apply(Mat worm, Mat filled) {
        try (Mat holes = new Mat(); Mat dist = new Mat()) {
            opencv_core.subtract(filled, worm, holes);
            opencv_imgproc.distanceTransform(holes, dist, opencv_imgproc.DIST_C, 3);
            double[] max = new double[1];
            opencv_core.minMaxLoc(dist, null, max, null, null, null);
            return max[0] >= settings.minHoleRadiusPx();
        }
    }
}
