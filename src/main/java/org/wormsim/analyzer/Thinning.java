package org.wormsim.analyzer;

import org.bytedeco.opencv.global.opencv_ximgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.ConfigException;
import org.wormsim.video.MatImages;

/**
 * Triple-pass thinning to a one-pixel-wide, 8-connected centre line that keeps the topology.
 * <ol>
 * <li>Passes 1 and 2: the two sub-iterations of a parallel thinning algorithm, alternated until
 * neither deletes a pixel: Guo &amp; Hall (1989, "Parallel thinning with two-subiteration
 * algorithms", CACM 32(3), algorithm A1) by default, or Zhang &amp; Suen (1984, "A fast parallel
 * algorithm for thinning digital patterns", CACM 27(3)). Both delete only simple, non-end border
 * pixels, so connectivity and holes are kept. The result is OpenCV's {@code ximgproc.thinning}'s,
 * pixel for pixel, computed by {@link ParallelThinning}, which visits only the border pixels that
 * OpenCV's re-scans the whole box for in every sub-iteration.</li>
 * <li>Pass 3, stair-step removal: a pixel whose two set 4-neighbours form an L (N and E, E and S,
 * S and W, or W and N) while the three pixels on the opposite side are clear is redundant for
 * 8-connectivity (its two neighbours touch diagonally) and is deleted. A hit-or-miss transform
 * per orientation, the four applied one after the other: within one orientation the two
 * neighbours that keep a deleted pixel's surroundings connected can never match the same
 * pattern, so deleting all matches at once is safe. This leaves no 4-connected staircase. The
 * result is OpenCV's {@code morphologyEx(MORPH_HITMISS)} with each kernel, computed here on the
 * line's pixels only ({@link #removeStairs}).</li>
 * </ol>
 * The image is padded by one clear pixel first (the thinning never visits the edge).
 */
public final class Thinning {
    /** The L-corners of pass 3 as 3×3 hit-or-miss kernels: 1 set, −1 clear, 0 either. */
    static final int[][] STAIRS = {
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

        /** OpenCV's code of the same algorithm ({@code ximgproc.THINNING_*}). */
        int opencv() {
            return opencv;
        }

    }

    /** @param algorithm the algorithm of passes 1 and 2 (JSON {@code "guo_hall"} or {@code "zhang_suen"}) */
    public record Settings(Algorithm algorithm) {
        public Settings {
            if (algorithm == null) {
                throw new ConfigException("algorithm", "is missing");
            }
        }
    }

    private final ParallelThinning parallel;

    public Thinning(Settings settings) {
        this.parallel = new ParallelThinning(settings.algorithm());
    }

    /** A new 8-bit Mat of {@code in}'s size (nonzero set) holding its one-pixel centre line; the caller closes it. */
    public Mat apply(Mat in) {
        return MatImages.toMat(line(in));
    }

    /** The one-pixel centre line of the 8-bit mask {@code in} (nonzero set). */
    public BinaryImage line(Mat in) {
        int cols = in.cols();
        int rows = in.rows();
        int w = cols + 2;
        int h = rows + 2;
        byte[] src = MatImages.bytes(in);
        byte[] px = new byte[w * h];
        for (int y = 0; y < rows; y++) {
            System.arraycopy(src, y * cols, px, (y + 1) * w + 1, cols);
        }
        int[] line = parallel.apply(px, w, h);
        removeStairs(px, w, line);
        boolean[] set = new boolean[cols * rows];
        for (int i : line) {
            if (px[i] != 0) {
                set[(i / w - 1) * cols + i % w - 1] = true;
            }
        }
        return BinaryImage.wrap(cols, rows, set);
    }

    /**
     * Pass 3 on a 0/1 image with a clear border: for each L-corner of {@link #STAIRS} in turn, every
     * set pixel matching it (on the image as that orientation found it) is deleted. The same as
     * OpenCV's {@code morphologyEx(MORPH_HITMISS)} with each kernel followed by subtracting the hits
     * ({@code ThinningTest} compares them), done here on the line's few pixels instead of the box.
     */
    static void removeStairs(byte[] px, int w, int h) {
        int n = 0;
        int[] set = new int[64];
        for (int y = 1; y < h - 1; y++) {
            for (int x = 1; x < w - 1; x++) {
                if (px[y * w + x] != 0) {
                    set = ParallelThinning.grow(set, n);
                    set[n++] = y * w + x;
                }
            }
        }
        removeStairs(px, w, java.util.Arrays.copyOf(set, n));
    }

    /** {@link #removeStairs(byte[], int, int)} when the set pixels (none on the border) are known: {@code set}. */
    static void removeStairs(byte[] px, int w, int[] set) {
        int n = set.length;
        int[] hits = new int[n];
        for (int[] k : STAIRS) {
            int m = 0;
            for (int j = 0; j < n; j++) {
                if (px[set[j]] != 0 && matches(px, set[j], w, k)) {
                    hits[m++] = set[j];
                }
            }
            for (int j = 0; j < m; j++) {
                px[hits[j]] = 0;
            }
        }
    }

    private static boolean matches(byte[] px, int i, int w, int[] k) {
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int want = k[(dy + 1) * 3 + dx + 1];
                int v = px[i + dy * w + dx];
                if (want == 1 && v == 0 || want == -1 && v != 0) {
                    return false;
                }
            }
        }
        return true;
    }
}
