package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The pose model's nearest-segment search ({@link PoseModel#nearest}), which starts from a guess
 * and skips segments by their midpoints, finds what the plain search over every segment finds: the
 * least squared distance, on the first segment that has it, with its parameter t, whatever the
 * guess. Chains that fold back onto themselves give exact ties between segments.
 */
class NearestSegmentTest {
    private static final int N = 24;

    /** The plain search: every segment, the first of least squared distance. */
    private static int plain(double[] xy, double px, double py, double[] out) {
        double best = Double.MAX_VALUE;
        int bestSeg = 0;
        double bestT = 0;
        double[] d = new double[2];
        for (int k = 0; k < N; k++) {
            PoseModel.segmentDistance(xy, k, px, py, d);
            if (d[0] < best) {
                best = d[0];
                bestSeg = k;
                bestT = d[1];
            }
        }
        out[0] = best;
        out[1] = bestT;
        return bestSeg;
    }

    private static double[] chain(Random r, boolean folded) {
        double[] p = new double[N + 3];
        p[0] = 50 + 20 * r.nextDouble();
        p[1] = 50 + 20 * r.nextDouble();
        p[2] = 2 * Math.PI * r.nextDouble();
        p[3] = folded ? 4 : 2 + 6 * r.nextDouble();
        for (int k = 1; k < N; k++) {
            p[3 + k] = folded ? (k == N / 2 + 3 || k == N / 2 - 4 ? Math.PI : 0) : 0.6 * (r.nextDouble() - 0.5);
        }
        return PoseModel.nodes(N, p);
    }

    @Test
    void findsThePlainSearchsSegmentDistanceAndParameterFromAnyGuess() {
        Random r = new Random(7);
        double[] a = new double[2];
        double[] b = new double[2];
        int ties = 0;
        for (int trial = 0; trial < 400; trial++) {
            double[] xy = chain(r, trial % 4 == 0);
            double[] mid = PoseModel.midpoints(N, xy);
            double pad = PoseModel.reachPad(N, xy);
            for (int s = 0; s < 50; s++) {
                double px = xy[2 * r.nextInt(N + 1)] + (s % 5 == 0 ? 0 : 30 * (r.nextDouble() - 0.5));
                double py = xy[2 * r.nextInt(N + 1) + 1] + (s % 5 == 0 ? 0 : 30 * (r.nextDouble() - 0.5));
                if (s % 7 == 0) {
                    int k = r.nextInt(N);
                    px = 0.5 * (xy[2 * k] + xy[2 * k + 2]);
                    py = 0.5 * (xy[2 * k + 1] + xy[2 * k + 3]);
                }
                int want = plain(xy, px, py, a);
                int got = PoseModel.nearest(N, xy, mid, pad, px, py, r.nextInt(N), b);
                String at = "trial " + trial + " point (" + px + ", " + py + ")";
                assertEquals(want, got, at);
                assertEquals(a[0], b[0], 0, at);
                assertEquals(a[1], b[1], 0, at);
                int equal = 0;
                for (int k = 0; k < N; k++) {
                    PoseModel.segmentDistance(xy, k, px, py, b);
                    equal += b[0] == a[0] ? 1 : 0;
                }
                ties += equal > 1 ? 1 : 0;
            }
        }
        assertEquals(true, ties > 100, "exact ties exercised: " + ties);
    }

    @Test
    void aChainWithoutNumbersGivesThePlainSearchsAnswer() {
        double[] xy = new double[2 * (N + 1)];
        java.util.Arrays.fill(xy, Double.NaN);
        double[] a = new double[2];
        double[] b = new double[2];
        int want = plain(xy, 3, 4, a);
        int got = PoseModel.nearest(N, xy, PoseModel.midpoints(N, xy), PoseModel.reachPad(N, xy), 3, 4, 5, b);
        assertEquals(want, got);
        assertEquals(a[0], b[0], 0);
    }
}
