package org.wormsim.analyzer;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.PriorityQueue;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * Endpoint pruning: of a one-pixel skeleton, keeps only the path between the two endpoints that
 * lie farthest apart along the skeleton (geodesic distance, steps of 1 and √2 px, by Dijkstra's
 * algorithm from every endpoint); side branches are dropped. An endpoint is a pixel with one
 * 8-neighbour, or with two that touch each other. A skeleton without endpoints is a closed loop.
 */
public final class EndpointPruning {
    /** Endpoints beyond this many are searched by a double sweep instead of from every one. */
    private static final int MAX_EXHAUSTIVE = 24;

    /**
     * The outcome.
     *
     * @param status {@code ok}, {@code loop} (no endpoints) or {@code no_worm} (empty skeleton)
     * @param path pixel centres from one end to the other in the image's coordinates, or null
     */
    public record Result(FrameStatus status, Spine path) {
    }

    public Result apply(BinaryImage skel) {
        int w = skel.width();
        int h = skel.height();
        int[] index = new int[w * h];
        Arrays.fill(index, -1);
        List<Integer> pix = new ArrayList<>();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                if (skel.get(x, y)) {
                    index[y * w + x] = pix.size();
                    pix.add(y * w + x);
                }
            }
        }
        int n = pix.size();
        if (n == 0) {
            return new Result(FrameStatus.NO_WORM, null);
        }
        if (n == 1) {
            int i = pix.get(0);
            return new Result(FrameStatus.OK, Spine.of(new double[] {i % w, i / w}));
        }
        int[][] nb = new int[n][];
        List<Integer> ends = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            int i = pix.get(k);
            int x = i % w;
            int y = i / w;
            int[] tmp = new int[8];
            int c = 0;
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    if ((dx != 0 || dy != 0) && skel.get(x + dx, y + dy)) {
                        tmp[c++] = index[(y + dy) * w + x + dx];
                    }
                }
            }
            nb[k] = Arrays.copyOf(tmp, c);
            if (c == 1 || (c == 2 && touching(pix.get(tmp[0]), pix.get(tmp[1]), w))) {
                ends.add(k);
            }
        }
        if (ends.isEmpty()) {
            return new Result(FrameStatus.LOOP, null);
        }
        int bestA = ends.get(0);
        int bestB = ends.get(0);
        double best = -1;
        int[] bestPrev = null;
        List<Integer> sources = ends.size() <= MAX_EXHAUSTIVE ? ends : List.of(farthest(ends.get(0), nb, pix, w, ends));
        for (int a : sources) {
            int[] prev = new int[n];
            double[] d = dijkstra(a, nb, pix, w, prev);
            for (int b : ends) {
                if (d[b] > best && Double.isFinite(d[b])) {
                    best = d[b];
                    bestA = a;
                    bestB = b;
                    bestPrev = prev;
                }
            }
        }
        List<Integer> chain = new ArrayList<>();
        for (int k = bestB; k != bestA; k = bestPrev[k]) {
            chain.add(k);
        }
        chain.add(bestA);
        double[] xy = new double[2 * chain.size()];
        for (int j = 0; j < chain.size(); j++) {
            int i = pix.get(chain.get(chain.size() - 1 - j));
            xy[2 * j] = i % w;
            xy[2 * j + 1] = i / w;
        }
        return new Result(FrameStatus.OK, Spine.of(xy));
    }

    private static boolean touching(int i, int j, int w) {
        return Math.abs(i % w - j % w) <= 1 && Math.abs(i / w - j / w) <= 1;
    }

    private static int farthest(int a, int[][] nb, List<Integer> pix, int w, List<Integer> ends) {
        double[] d = dijkstra(a, nb, pix, w, new int[nb.length]);
        int best = a;
        for (int b : ends) {
            if (Double.isFinite(d[b]) && d[b] > d[best]) {
                best = b;
            }
        }
        return best;
    }

    private static double[] dijkstra(int src, int[][] nb, List<Integer> pix, int w, int[] prev) {
        int n = nb.length;
        double[] d = new double[n];
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        Arrays.fill(prev, -1);
        d[src] = 0;
        PriorityQueue<double[]> q = new PriorityQueue<>((u, v) -> Double.compare(u[0], v[0]));
        q.add(new double[] {0, src});
        while (!q.isEmpty()) {
            double[] top = q.poll();
            int u = (int) top[1];
            if (top[0] > d[u]) {
                continue;
            }
            int pu = pix.get(u);
            for (int v : nb[u]) {
                int pv = pix.get(v);
                double step = (pu % w != pv % w && pu / w != pv / w) ? Math.sqrt(2) : 1;
                double nd = d[u] + step;
                if (nd < d[v]) {
                    d[v] = nd;
                    prev[v] = u;
                    q.add(new double[] {nd, v});
                }
            }
        }
        return d;
    }
}
