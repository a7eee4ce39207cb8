package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * The worm's body learned from its clean frames, and a path's thin end judged against it: a worm
 * whose half-width rises from 1 px at the tips to 10 px over the first fifth of its length.
 */
class LearnedBodyTest {
    private static final int K = FrameAnalysis.PROFILE;

    private static double[] worm() {
        double[] hw = new double[K];
        for (int j = 0; j < K; j++) {
            double fromTip = Math.min(j, K - 1 - j) / (K - 1.0);
            hw[j] = Math.min(10, 1 + 9 * fromTip / 0.2);
        }
        return hw;
    }

    private static FrameAnalysis clean(double[] hw, double lengthPx) {
        BinaryImage mask = BinaryImage.of(4, 1, new boolean[] {true, true, true, false});
        return new FrameAnalysis(FrameStatus.OK, Spine.of(new double[] {0, 0, lengthPx, 0}), new Box(0, 0, 4, 1), mask, null,
                null, new double[] {2, 2}, hw);
    }

    @Test
    void learnsTheMediansOfLengthProfileAndAreaAndForgetsTheOldest() {
        LearnedBody b = new LearnedBody();
        assertFalse(b.known());
        assertNull(b.body());
        for (int i = 0; i < LearnedBody.FRAMES; i++) {
            b.learn(clean(worm(), 100));
        }
        b.learn(clean(worm(), 500));
        assertEquals(100, b.body().lengthPx(), 1e-12, "one odd frame does not move the median");
        for (int i = 0; i < LearnedBody.FRAMES; i++) {
            b.learn(clean(worm(), 200));
        }
        assertEquals(200, b.body().lengthPx(), 1e-12, "only the last 50 frames count");
        assertEquals(3, b.areaPx(), 1e-12);
        assertEquals(worm()[3], b.body().halfWidthsPx()[3], 1e-12);
    }

    @Test
    void anEndThinnerThanHalfTheWormAtBothSamplesNextToItsTipIsThin() {
        LearnedBody b = new LearnedBody();
        assertNull(b.thinEnd(worm(), 0.5), "nothing learned yet");
        b.learn(clean(worm(), 100));
        assertNull(b.thinEnd(worm(), 0.5), "the worm's own profile");

        double[] track = worm();
        track[K - 2] = 1.2;
        track[K - 3] = 1.5;
        track[K - 4] = 1.6;
        ThinEnd t = b.thinEnd(track, 0.5);
        assertFalse(t.atFirst(), "the last end runs along the track");
        assertEquals(3.5 / (K - 1), t.fraction(), 1e-12, "three thin samples next to the tip, and half a spacing");
        assertNull(b.thinEnd(track, 0), "0 turns the check off");

        double[] one = worm();
        one[1] = 1.2;
        assertNull(b.thinEnd(one, 0.5), "a single thin sample next to the tip is noise at a tapering tip");
        one[2] = 2.0;
        assertTrue(b.thinEnd(one, 0.5).atFirst());
    }
}
