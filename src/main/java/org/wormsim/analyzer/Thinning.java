package org.wormsim.analyzer;

import java.util.Locale;
import org.bytedeco.javacpp.indexer.IntIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.global.opencv_ximgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.wormsim.model.ConfigException;

/**
 * Triple-pass thinning to a one-pixel-wide, 8-connected centre line that keeps the topology.
 * <ol>
 * <li>Passes 1 and 2: the two sub-iterations of a parallel thinning algorithm, alternated until
 * neither deletes a pixel, by OpenCV's {@code ximgproc.thinning}: Guo &amp; Hall (1989,
 * "Parallel thinning with two-subiteration algorithms", CACM 32(3), algorithm A1) by default, or
 * Zhang &amp; Suen (1984, "A fast parallel algorithm for thinning digital patterns", CACM 27(3)).
 * Both delete only simple, non-end border pixels, so connectivity and holes are kept.</li>
 * <li>Pass 3, stair-step removal: a pixel whose two set 4-neighbours form an L (N and E, E and S,
 * S and W, or W and N) while the three pixels on the opposite side are clear is redundant for
 * 8-connectivity (its two neighbours touch diagonally) and is deleted. One OpenCV hit-or-miss
 * transform ({@code morphologyEx(MORPH_HITMISS)}) per orientation, the four applied one after
 * the other: within one orientation the two neighbours that keep a deleted pixel's surroundings
 * connected can never match the same pattern, so deleting all matches at once is safe. This
 * leaves no 4-connected staircase.</li>
 * </ol>
 * The image is padded by one clear pixel first ({@code ximgproc.thinning} never visits the edge).
 */
public final class Thinning {
    /** The L-corners of pass 3 as 3×3 hit-or-miss kernels: 1 set, −1 clear, 0 either. */
    private static final int[][] STAIRS = {
        {0, 1, 0, -1, 1, 1, -1, -1, 0},
        {-1, -1, 0, -1, 1, 1, 0, 1, 0},
        {0, -1, -1, 1, 1, -1, 0, 1, 0},
        {0, 1, 0, 1, 1, -1, 0, -1, -1},
    };

    /** Which two-sub-iteration algorithm runs in passes 1 and 2. */
    public enum Algorithm {
        GUO_HALL(opencv_ximgproc.THINNING_GUOHALL), ZHANG_SUEN(opencv_ximgproc.THINNING_ZHANGSUEN);

        private final int opencv;

        Algorithm(int opencv) {
            this.opencv = opencv;
        }

        static Algorithm parse(String s) {
            for (Algorithm a : values()) {
                if (a.name().toLowerCase(Locale.ROOT).equals(s)) {
                    return a;
                }
            }
            throw new ConfigException("algorithm", "must be guo_hall or zhang_suen, got '" + s + "'");
        }
    }

    /** @param algorithm {@code guo_hall} or {@code zhang_suen} */
    public record Settings(String algorithm) {
        public Settings {
            Algorithm.parse(algorithm);
        }

        public Algorithm parsed() {
            return Algorithm.parse(algorithm);
        }
    }

    private final Algorithm algorithm;

    public Thinning(Settings settings) {
        this.algorithm = settings.parsed();
    }

    /** A new 8-bit Mat of {@code in}'s size (nonzero set) holding its one-pixel centre line; the caller closes it. */
    public Mat apply(Mat in) {
        Mat out = new Mat();
        try (Mat padded = new Mat(); Mat thin = new Mat(); Mat hits = new Mat(); Scalar zero = new Scalar(0.0);
                Rect inner = new Rect(1, 1, in.cols(), in.rows())) {
            opencv_core.copyMakeBorder(in, padded, 1, 1, 1, 1, opencv_core.BORDER_CONSTANT, zero);
            opencv_ximgproc.thinning(padded, thin, algorithm.opencv);
            for (int[] k : STAIRS) {
                try (Mat kernel = kernel(k)) {
                    opencv_imgproc.morphologyEx(thin, hits, opencv_imgproc.MORPH_HITMISS, kernel);
                    opencv_core.subtract(thin, hits, thin);
                }
            }
            try (Mat view = new Mat(thin, inner)) {
                view.copyTo(out);
            }
        }
        return out;
    }

    private static Mat kernel(int[] k) {
        Mat m = new Mat(3, 3, opencv_core.CV_32S);
        try (IntIndexer ix = m.createIndexer()) {
            for (int i = 0; i < 9; i++) {
                ix.put(i / 3, i % 3, k[i]);
            }
        }
        return m;
    }
}
