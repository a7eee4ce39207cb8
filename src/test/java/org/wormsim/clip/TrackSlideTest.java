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
