package org.wormsim.analyzer;

import java.util.Arrays;

/**
 * Passes 1 and 2 of {@link Thinning}: a two-sub-iteration parallel thinning, Guo &amp; Hall (1989,
 * CACM 32(3), algorithm A1) or Zhang &amp; Suen (1984, CACM 27(3)), with exactly the deletion tests
 * and stopping rule of OpenCV's {@code ximgproc.thinning} (each sub-iteration marks every pixel
 * that passes its test on the image as the sub-iteration found it, then deletes them all; stop
 * when a pair of sub-iterations deleted nothing; the image's outermost rows and columns are never
 * visited), so the result is the same pixel for pixel ({@code ThinningTest} compares them).
 * <p>
 * Written here for speed: OpenCV's re-examines every pixel of the image in every sub-iteration,
 * about 20 of them for a 20-px-wide worm, though only border pixels (set, with a clear
 * 8-neighbour) can pass either test; this one examines only those, keeping the set of border
 * pixels up to date as deletions expose new ones, and looks each test up in a table of the 256
 * neighbourhoods built from OpenCV's expressions (docs/ANALYZER.md, Speed). Each listed pixel's
 * neighbourhood code is read from the image once, when it is listed, and then kept up to date by
 * clearing one bit for each neighbour deleted.
 */
final class ParallelThinning {
    private final Thinning.Algorithm algorithm;
    /** Whether a pixel is deleted, by sub-iteration and neighbourhood code (bit j−2 set: p_j set). */
    private final boolean[][] deleted = new boolean[2][256];

    ParallelThinning(Thinning.Algorithm algorithm) {
        this.algorithm = algorithm;
        for (int iter = 0; iter < 2; iter++) {
            for (int code = 0; code < 256; code++) {
                int[] p = new int[10];
                for (int j = 2; j <= 9; j++) {
                    p[j] = code >> (j - 2) & 1;
                }
                deleted[iter][code] = test(p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], iter);
            }
        }
    }

    /**
     * Thins {@code px} in place.
     *
     * @param px the image, row-major, nonzero set; on return 1 on the centre line, 0 elsewhere
     * @param w its width
     * @param h its height
     * @return the indices of the centre line's pixels, in no particular order: every pixel left
     *     set was examined last as a border pixel (ThinningTest checks that they are all there)
     */
    int[] apply(byte[] px, int w, int h) {
        boolean[] queued = new boolean[px.length];
        for (int x = 0; x < w; x++) {
            edge(px, queued, x);
            edge(px, queued, (h - 1) * w + x);
        }
        for (int y = 0; y < h; y++) {
            edge(px, queued, y * w);
            edge(px, queued, y * w + w - 1);
        }
        int[] border = new int[64];
        int n = 0;
        for (int y = 1; y < h - 1; y++) {
            for (int x = 1; x < w - 1; x++) {
                int i = y * w + x;
                if (px[i] != 0) {
                    px[i] = 1;
                    if (exposed(px, i, w)) {
                        border = grow(border, n);
                        border[n++] = i;
                        queued[i] = true;
                    }
                }
            }
        }
        byte[] codes = new byte[px.length];
        for (int k = 0; k < n; k++) {
            codes[border[k]] = (byte) code(px, border[k], w);
        }
        int[] marked = new int[64];
        int[] around = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int iter = 0; iter < 2; iter++) {
                boolean[] del = deleted[iter];
                if (marked.length < n) {
                    marked = new int[Math.max(n, 2 * marked.length)];
                }
                int m = 0;
                int kept = 0;
                for (int k = 0; k < n; k++) {
                    int i = border[k];
                    if (del[codes[i] & 0xFF]) {
                        marked[m++] = i;
                    } else {
                        border[kept++] = i;
                    }
                }
                if (m == 0) {
                    continue;
                }
                changed = true;
                n = kept;
                for (int k = 0; k < m; k++) {
                    px[marked[k]] = 0;
                }
                for (int k = 0; k < m; k++) {
                    int c = marked[k];
                    for (int j = 0; j < 8; j++) {
                        int i = c + around[j];
                        if (px[i] == 0) {
                            continue;
                        }
                        if (queued[i]) {
                            codes[i] &= (byte) ~(1 << (BIT_OF_DELETED >>> 4 * j & 7));
                        } else {
                            border = grow(border, n);
                            border[n++] = i;
                            queued[i] = true;
                            codes[i] = (byte) code(px, i, w);
                        }
                    }
                }
            }
        }
        return Arrays.copyOf(border, n);
    }

    /**
     * Bit j·4 … j·4+3: the bit of {@link #code} that, for the neighbour at {@code around[j]} of a
     * deleted pixel, is the deleted pixel (at offset −{@code around[j]} from it: SE, S, SW, E, W, NE,
     * N, NW, bits 3, 4, 5, 2, 6, 1, 0, 7).
     */
    private static final int BIT_OF_DELETED = 0x70162543;

    /** Makes the edge pixel {@code i} 0 or 1 and never to be listed (the thinning does not visit the image's edge). */
    private static void edge(byte[] px, boolean[] queued, int i) {
        px[i] = (byte) (px[i] != 0 ? 1 : 0);
        queued[i] = true;
    }

    /** {@code a}, or a copy twice as long when {@code n} elements already fill it. */
    static int[] grow(int[] a, int n) {
        return n < a.length ? a : Arrays.copyOf(a, 2 * a.length);
    }

    private static boolean exposed(byte[] px, int i, int w) {
        return px[i - w - 1] == 0 || px[i - w] == 0 || px[i - w + 1] == 0 || px[i - 1] == 0 || px[i + 1] == 0
                || px[i + w - 1] == 0 || px[i + w] == 0 || px[i + w + 1] == 0;
    }

    /** The neighbourhood code of pixel {@code i}: p2 (north) … p9 (north-west) clockwise as bits 0 … 7. */
    private static int code(byte[] px, int i, int w) {
        return px[i - w] | px[i - w + 1] << 1 | px[i + 1] << 2 | px[i + w + 1] << 3 | px[i + w] << 4
                | px[i + w - 1] << 5 | px[i - 1] << 6 | px[i - w - 1] << 7;
    }

    /** OpenCV's test of sub-iteration {@code iter} (0 or 1) on the neighbours p2 … p9, each 0 or 1. */
    private boolean test(int p2, int p3, int p4, int p5, int p6, int p7, int p8, int p9, int iter) {
        if (algorithm == Thinning.Algorithm.ZHANG_SUEN) {
            int a = (p2 == 0 && p3 == 1 ? 1 : 0) + (p3 == 0 && p4 == 1 ? 1 : 0) + (p4 == 0 && p5 == 1 ? 1 : 0)
                    + (p5 == 0 && p6 == 1 ? 1 : 0) + (p6 == 0 && p7 == 1 ? 1 : 0) + (p7 == 0 && p8 == 1 ? 1 : 0)
                    + (p8 == 0 && p9 == 1 ? 1 : 0) + (p9 == 0 && p2 == 1 ? 1 : 0);
            int b = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
            int m1 = iter == 0 ? p2 * p4 * p6 : p2 * p4 * p8;
            int m2 = iter == 0 ? p4 * p6 * p8 : p2 * p6 * p8;
            return a == 1 && b >= 2 && b <= 6 && m1 == 0 && m2 == 0;
        }
        int c = ((1 - p2) & (p3 | p4)) + ((1 - p4) & (p5 | p6)) + ((1 - p6) & (p7 | p8)) + ((1 - p8) & (p9 | p2));
        int n1 = (p9 | p2) + (p3 | p4) + (p5 | p6) + (p7 | p8);
        int n2 = (p2 | p3) + (p4 | p5) + (p6 | p7) + (p8 | p9);
        int nn = Math.min(n1, n2);
        int m = iter == 0 ? (p6 | p7 | (1 - p9)) & p8 : (p2 | p3 | (1 - p5)) & p4;
        return c == 1 && nn >= 2 && nn <= 3 && m == 0;
    }
}
