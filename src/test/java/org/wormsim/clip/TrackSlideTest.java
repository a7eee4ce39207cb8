package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The slide of a line along itself, on lines whose slide is known by construction. */
class TrackSlideTest {
    private static final int N = 24;

    /** N+1 nodes 5 px apart along a sine of amplitude 20 px and wavelength 80 px, from x = x0. */
    private static double[] sine(double x0) {
        double[] dense = new double[2 * 4001];
        for (int i = 0; i <= 4000; i++) {
            double x = x0 + i * 0.05;
            dense[2 * i] = x;
            dense[2 * i + 1] = 20 * Math.sin(2 * Math.PI * x / 80);
        }
        double[] out = new double[2 * (N + 1)];
        double arc = 0;
        int k = 0;
        for (int i = 0; i <= 4000 && k <= N; i++) {
            if (i > 0) {
                arc += Math.hypot(dense[2 * i] - dense[2 * i - 2], dense[2 * i + 1] - dense[2 * i - 1]);
            }
            if (arc >= 5 * k) {
                out[2 * k] = dense[2 * i];
                out[2 * k + 1] = dense[2 * i + 1];
                k++;
            }
        }
        return out;
    }

    @Test
    void aStraightLineSlidMovesAlongItselfByTheSlide() {
        double[] line = new double[2 * (N + 1)];
        for (int i = 0; i <= N; i++) {
            line[2 * i] = 10 + 3 * i;
            line[2 * i + 1] = 7 + 4 * i;
        }
        double[] s = TrackSlide.slid(line, 2.5);
        for (int i = 0; i <= N; i++) {
            assertEquals(10 + 3 * i + 1.5, s[2 * i], 1e-9);
            assertEquals(7 + 4 * i + 2.0, s[2 * i + 1], 1e-9);
        }
    }

    @Test
    void theSlideBetweenAWaveAndTheSameWaveFurtherOnIsFound() {
        double[] from = sine(0);
        double[] to = TrackSlide.slid(from, -3.7);
        assertEquals(-3.7, TrackSlide.between(from, to), 5.0 / 50);
    }

    /**
     * The search gives up on a slide once its sum can no longer win; on lines that are no slid copy
     * of each other (noise, a bend that changed, the worm turned round) its answer is still that of
     * the plain grid: every slide's whole mean distance, the least one, the first of equal ones.
     */
    @Test
    void theSlideIsTheWholeGridsLeastMeanDistance() {
        java.util.Random rnd = new java.util.Random(7);
        double[] base = sine(0);
        for (int trial = 0; trial < 200; trial++) {
            double[] to = TrackSlide.slid(sine(trial % 7), rnd.nextGaussian() * 4);
            for (int i = 0; i < to.length; i++) {
                to[i] += rnd.nextGaussian() * (trial % 3);
            }
            if (trial % 5 == 0) {
                to = Continuity.reversed(to);
            }
            double[] from = trial % 11 == 0 ? to.clone() : base;
            double step = 0;
            for (int k = 0; k + 3 < from.length; k += 2) {
                step += Math.hypot(from[k + 2] - from[k], from[k + 3] - from[k + 1]);
            }
            step /= N;
            double best = 0;
            double bestD = Double.POSITIVE_INFINITY;
            for (int k = -100; k <= 100; k++) {
                double d = Continuity.distance(TrackSlide.slid(from, k * step / 50), to);
                if (d < bestD) {
                    bestD = d;
                    best = k * step / 50;
                }
            }
            assertEquals(best, TrackSlide.between(from, to), 0.0, "trial " + trial);
        }
    }

    @Test
    void thePredictionIsTheMedianOfRecentSlidesInTheNodesOwnOrder() {
        TrackSlide t = new TrackSlide();
        double[] a = sine(0);
        t.observe(a, false);
        double[] prev = a;
        double[] steps = {-1, -2, -9, -2, -1.5};
        for (double s : steps) {
            double[] next = TrackSlide.slid(prev, s);
            t.observe(next, true);
            prev = next;
        }
        assertEquals(-2, t.predicted(true), 0.11);
        assertEquals(2, t.predicted(false), 0.11);
        boolean same = t.observe(Continuity.reversed(TrackSlide.slid(prev, -2)), true);
        assertEquals(false, same);
        assertEquals(2, t.predicted(same), 0.11);
    }

    @Test
    void aGapForgetsTheSlidesSeenBeforeIt() {
        TrackSlide t = new TrackSlide();
        double[] a = sine(0);
        t.observe(a, false);
        t.observe(TrackSlide.slid(a, -2), true);
        t.observe(TrackSlide.slid(a, -4), false);
        assertEquals(0, t.predicted(true));
    }
}
