package org.wormsim.analyzer;

import java.util.Arrays;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.base.BinaryImage;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.MatImages;

/**
 * Endpoint pruning: of a one-pixel skeleton, keeps only the path between the two endpoints that
 * lie farthest apart along the skeleton (geodesic distance, steps of 1 and √2 px, by Dijkstra's
 * algorithm from every endpoint); side branches are dropped. An endpoint is a pixel with one
 * 8-neighbour, or with two that touch each other. A skeleton without endpoints is a closed loop.
 * Written here: OpenCV has no geodesic pruning of a skeleton.
 */
public final class EndpointPruning {
    /** Endpoints beyond this many are searched by a double sweep instead of from every one. */
    private static final int MAX_EXHAUSTIVE = 24;
    private static final double SQRT2 = Math.sqrt(2);

    /**
     * The outcome.
     *
     * @param status {@code ok}, {@code loop} (no endpoints) or {@code no_worm} (empty skeleton)
     * @param path pixel centres from one end to the other in the image's coordinates, or null
     */
    public record Result(FrameStatus status, Spine path) {
    }

    /** The pruned path of the one-pixel skeleton {@code skel} (8-bit, nonzero set). */
    public Result apply(Mat skel) {
        return apply(MatImages.binary(skel));
    }

    /** The pruned path of the one-pixel skeleton {@code skel}. */
    public Result apply(BinaryImage skel) {
        int w = skel.width();
        int h = skel.height();
        int[] index = new int[w * h];
        Arrays.fill(index, -1);
        int n = 0;
        int[] pix = new int[64];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                if (skel.get(x, y)) {
                    pix = ParallelThinning.grow(pix, n);
                    index[y * w + x] = n;
                    pix[n++] = y * w + x;
                }
            }
        }
        if (n == 0) {
            return new Result(FrameStatus.NO_WORM, null);
        }
        if (n == 1) {
            return new Result(FrameStatus.OK, Spine.of(new double[] {pix[0] % w, pix[0] / w}));
        }
        // neighbours of node k: nb[8k … 8k+deg[k]-1]; diagonal steps flagged in diag
        int[] nb = new int[8 * n];
        boolean[] diag = new boolean[8 * n];
        int[] deg = new int[n];
        int[] ends = new int[n];
        int nEnds = 0;
        for (int k = 0; k < n; k++) {
            int x = pix[k] % w;
            int y = pix[k] / w;
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    if ((dx != 0 || dy != 0) && skel.get(x + dx, y + dy)) {
                        nb[8 * k + deg[k]] = index[(y + dy) * w + x + dx];
                        diag[8 * k + deg[k]] = dx != 0 && dy != 0;
                        deg[k]++;
                    }
                }
            }
            if (deg[k] == 1 || (deg[k] == 2 && touching(pix[nb[8 * k]], pix[nb[8 * k + 1]], w))) {
                ends[nEnds++] = k;
            }
        }
        if (nEnds == 0) {
            return new Result(FrameStatus.LOOP, null);
        }
        int[] sources = nEnds <= MAX_EXHAUSTIVE ? Arrays.copyOf(ends, nEnds)
                : new int[] {farthest(ends[0], nb, diag, deg, ends, nEnds)};
        int bestA = ends[0];
        int bestB = ends[0];
        double best = -1;
        int[] bestPrev = null;
        double[] d = new double[n];
        for (int a : sources) {
            int[] prev = new int[n];
            dijkstra(a, nb, diag, deg, d, prev);
            for (int j = 0; j < nEnds; j++) {
                int b = ends[j];
                if (Double.isFinite(d[b]) && d[b] > best) {
                    best = d[b];
                    bestA = a;
                    bestB = b;
                    bestPrev = prev;
                }
            }
        }
        int len = 1;
        for (int k = bestB; k != bestA; k = bestPrev[k]) {
            len++;
        }
        double[] xy = new double[2 * len];
        int j = len - 1;
        for (int k = bestB; ; k = bestPrev[k]) {
            xy[2 * j] = pix[k] % w;
            xy[2 * j + 1] = pix[k] / w;
            j--;
            if (k == bestA) {
                break;
            }
        }
        return new Result(FrameStatus.OK, Spine.of(xy));
    }

    private static boolean touching(int i, int j, int w) {
        return Math.abs(i % w - j % w) <= 1 && Math.abs(i / w - j / w) <= 1;
    }

    private static int farthest(int a, int[] nb, boolean[] diag, int[] deg, int[] ends, int nEnds) {
        double[] d = new double[deg.length];
        dijkstra(a, nb, diag, deg, d, new int[deg.length]);
        int best = a;
        for (int j = 0; j < nEnds; j++) {
            if (Double.isFinite(d[ends[j]]) && d[ends[j]] > d[best]) {
                best = ends[j];
            }
        }
        return best;
    }

    /** Geodesic distances from {@code src} into {@code d} (∞ when unreachable), predecessors into {@code prev}. */
    private static void dijkstra(int src, int[] nb, boolean[] diag, int[] deg, double[] d, int[] prev) {
        int n = deg.length;
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        Arrays.fill(prev, -1);
        // binary min-heap of (key, node), lazy deletion; at most one entry per edge relaxation
        double[] key = new double[8 * n + 1];
        int[] node = new int[8 * n + 1];
        int size = 0;
        d[src] = 0;
        key[0] = 0;
        node[0] = src;
        size = 1;
        while (size > 0) {
            double du = key[0];
            int u = node[0];
            size--;
            key[0] = key[size];
            node[0] = node[size];
            siftDown(key, node, size);
            if (du > d[u]) {
                continue;
            }
            for (int e = 8 * u; e < 8 * u + deg[u]; e++) {
                int v = nb[e];
                double nd = du + (diag[e] ? SQRT2 : 1);
                if (nd < d[v]) {
                    d[v] = nd;
                    prev[v] = u;
                    int i = size++;
                    while (i > 0 && key[(i - 1) / 2] > nd) {
                        key[i] = key[(i - 1) / 2];
                        node[i] = node[(i - 1) / 2];
                        i = (i - 1) / 2;
                    }
                    key[i] = nd;
                    node[i] = v;
                }
            }
        }
    }

    private static void siftDown(double[] key, int[] node, int size) {
        int i = 0;
        while (true) {
            int l = 2 * i + 1;
            if (l >= size) {
                return;
            }
            int c = l + 1 < size && key[l + 1] < key[l] ? l + 1 : l;
            if (key[c] >= key[i]) {
                return;
            }
            double tk = key[i];
            int tn = node[i];
            key[i] = key[c];
            node[i] = node[c];
            key[c] = tk;
            node[c] = tn;
            i = c;
        }
    }
}
