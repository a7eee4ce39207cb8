package org.wormsim.analyzer;

import java.util.Locale;
import org.wormsim.model.ConfigException;

/**
 * Triple-pass thinning to a one-pixel-wide, 8-connected centre line that keeps the topology.
 * <ol>
 * <li>Pass 1, sub-iteration A, and pass 2, sub-iteration B, of a parallel thinning algorithm,
 * alternated until neither deletes a pixel: Guo &amp; Hall (1989, "Parallel thinning with
 * two-subiteration algorithms", CACM 32(3), algorithm A1) by default, or Zhang &amp; Suen (1984, "A
 * fast parallel algorithm for thinning digital patterns", CACM 27(3)). Both delete only simple,
 * non-end border pixels, so connectivity and holes are kept.</li>
 * <li>Pass 3, stair-step removal: a pixel whose two set 4-neighbours form an L (N and E, E and S,
 * S and W, or W and N) while the three pixels on the opposite side are clear is redundant for
 * 8-connectivity (its two neighbours touch diagonally) and is deleted, in raster order so two
 * adjacent corners are never removed together. This leaves no 4-connected staircase.</li>
 * </ol>
 */
public final class Thinning {
    /** Which two-sub-iteration algorithm runs in passes 1 and 2. */
    public enum Algorithm {
        GUO_HALL, ZHANG_SUEN;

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
    /** Deletion verdict per sub-iteration and 8-neighbour pattern (bit k−2 = P_k, P2 north, clockwise). */
    private final boolean[][] deletable = new boolean[2][256];

    public Thinning(Settings settings) {
        this.algorithm = settings.parsed();
        for (int iter = 0; iter < 2; iter++) {
            for (int m = 0; m < 256; m++) {
                boolean p2 = (m & 1) != 0;
                boolean p3 = (m & 2) != 0;
                boolean p4 = (m & 4) != 0;
                boolean p5 = (m & 8) != 0;
                boolean p6 = (m & 16) != 0;
                boolean p7 = (m & 32) != 0;
                boolean p8 = (m & 64) != 0;
                boolean p9 = (m & 128) != 0;
                deletable[iter][m] = algorithm == Algorithm.GUO_HALL
                        ? guoHall(iter, p2, p3, p4, p5, p6, p7, p8, p9)
                        : zhangSuen(iter, p2, p3, p4, p5, p6, p7, p8, p9);
            }
        }
    }

    public BinaryImage apply(BinaryImage in) {
        int w = in.width() + 2;
        int h = in.height() + 2;
        boolean[] p = new boolean[w * h];
        boolean[] src = in.raw();
        for (int y = 0; y < in.height(); y++) {
            System.arraycopy(src, y * in.width(), p, (y + 1) * w + 1, in.width());
        }
        int[] live = new int[in.count()];
        int n = 0;
        for (int i = 0; i < p.length; i++) {
            if (p[i]) {
                live[n++] = i;
            }
        }
        int[] del = new int[n];
        boolean changed = true;
        while (changed) {
            int before = n;
            n = subIteration(p, live, n, del, w, 0);
            n = subIteration(p, live, n, del, w, 1);
            changed = n < before;
        }
        removeStairs(p, w, h);
        boolean[] out = new boolean[in.width() * in.height()];
        for (int y = 0; y < in.height(); y++) {
            System.arraycopy(p, (y + 1) * w + 1, out, y * in.width(), in.width());
        }
        return BinaryImage.wrap(in.width(), in.height(), out);
    }

    /**
     * One parallel sub-iteration over the {@code n} live pixels: marks the deletable ones against
     * the unchanged image, then deletes them and compacts {@code live}; returns the new count.
     */
    private int subIteration(boolean[] p, int[] live, int n, int[] del, int w, int iter) {
        int d = 0;
        boolean[] table = deletable[iter];
        for (int k = 0; k < n; k++) {
            int i = live[k];
            int m = (p[i - w] ? 1 : 0) | (p[i - w + 1] ? 2 : 0) | (p[i + 1] ? 4 : 0) | (p[i + w + 1] ? 8 : 0)
                    | (p[i + w] ? 16 : 0) | (p[i + w - 1] ? 32 : 0) | (p[i - 1] ? 64 : 0) | (p[i - w - 1] ? 128 : 0);
            if (table[m]) {
                del[d++] = k;
            }
        }
        if (d == 0) {
            return n;
        }
        for (int j = 0; j < d; j++) {
            p[live[del[j]]] = false;
        }
        int m = 0;
        for (int k = 0; k < n; k++) {
            if (p[live[k]]) {
                live[m++] = live[k];
            }
        }
        return m;
    }

    private static int b(boolean v) {
        return v ? 1 : 0;
    }

    private static boolean guoHall(int iter, boolean p2, boolean p3, boolean p4, boolean p5, boolean p6,
            boolean p7, boolean p8, boolean p9) {
        int c = b(!p2 && (p3 || p4)) + b(!p4 && (p5 || p6)) + b(!p6 && (p7 || p8)) + b(!p8 && (p9 || p2));
        int n1 = b(p9 || p2) + b(p3 || p4) + b(p5 || p6) + b(p7 || p8);
        int n2 = b(p2 || p3) + b(p4 || p5) + b(p6 || p7) + b(p8 || p9);
        int n = Math.min(n1, n2);
        boolean m = iter == 0 ? ((p2 || p3 || !p5) && p4) : ((p6 || p7 || !p9) && p8);
        return c == 1 && n >= 2 && n <= 3 && !m;
    }

    private static boolean zhangSuen(int iter, boolean p2, boolean p3, boolean p4, boolean p5, boolean p6,
            boolean p7, boolean p8, boolean p9) {
        int bn = b(p2) + b(p3) + b(p4) + b(p5) + b(p6) + b(p7) + b(p8) + b(p9);
        int a = b(!p2 && p3) + b(!p3 && p4) + b(!p4 && p5) + b(!p5 && p6) + b(!p6 && p7) + b(!p7 && p8)
                + b(!p8 && p9) + b(!p9 && p2);
        boolean m1 = iter == 0 ? (p2 && p4 && p6) : (p2 && p4 && p8);
        boolean m2 = iter == 0 ? (p4 && p6 && p8) : (p2 && p6 && p8);
        return bn >= 2 && bn <= 6 && a == 1 && !m1 && !m2;
    }

    /** Pass 3: deletes L-corner pixels of 4-connected staircases (see the class comment). */
    private static void removeStairs(boolean[] p, int w, int h) {
        for (int y = 1; y < h - 1; y++) {
            for (int x = 1; x < w - 1; x++) {
                int i = y * w + x;
                if (!p[i]) {
                    continue;
                }
                boolean n = p[i - w];
                boolean e = p[i + 1];
                boolean s = p[i + w];
                boolean wv = p[i - 1];
                boolean ne = p[i - w + 1];
                boolean se = p[i + w + 1];
                boolean sw = p[i + w - 1];
                boolean nw = p[i - w - 1];
                if ((n && e && !s && !wv && !sw) || (e && s && !n && !wv && !nw)
                        || (s && wv && !n && !e && !ne) || (wv && n && !s && !e && !se)) {
                    p[i] = false;
                }
            }
        }
    }
}
