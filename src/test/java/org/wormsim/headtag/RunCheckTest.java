package org.wormsim.headtag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.headtag.HeadTracker.Decision;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

class RunCheckTest {
    private static final double FPS = 10;
    private static final SyntheticWorm WORM = new SyntheticWorm(300, 20, 0.6, 0.4);

    /** The worm's shape at time t, placed so that its head sits at (hx, 500) pointing toward +x or −x. */
    private static Spine placed(double t, double hx, boolean facingLeft) {
        double[] xy = WORM.at(t, SyntheticWorm.uniform(150)).toArray();
        double x0 = xy[0];
        double y0 = xy[1];
        for (int k = 0; k < xy.length; k += 2) {
            double dx = xy[k] - x0;
            double dy = xy[k + 1] - y0;
            xy[k] = hx + (facingLeft ? -dx : dx);
            xy[k + 1] = 500 + (facingLeft ? -dy : dy);
        }
        return Spine.of(xy);
    }

    /**
     * 6 s crawling with the head at x = 1000, a 2 s coil without a path, then 6 s crawling with the
     * worm turned round so that its head is where its tail was: proximity re-acquires the wrong end.
     */
    private static List<CentreLineFrame> coilAndTurn() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 140; i++) {
            double t = i / FPS;
            if (i >= 60 && i < 80) {
                frames.add(new CentreLineFrame(i, t, FrameStatus.LOOP, null));
            } else {
                Spine s = i < 60 ? placed(t, 1000, false) : placed(t, 1000 - 280, true);
                frames.add(new CentreLineFrame(i, t, FrameStatus.OK, i % 3 == 0 ? s.reversed() : s));
            }
        }
        return frames;
    }

    @Test
    void trackerSplitsRunsAtLongGaps() {
        HeadTracker.Result r = new HeadTracker().track(coilAndTurn(), new HeadTag(0, 1000, 500, HeadTag.Source.MANUAL, 1));

        assertEquals(2, r.runs().size());
        assertTrue(r.runs().get(0).tagged());
        assertEquals(80, r.runs().get(1).from());
    }

    @Test
    void turnsRoundALongRunThatProximityOrientedTailFirst() {
        HeadTracker.Result tracked = new HeadTracker().track(coilAndTurn(), new HeadTag(0, 1000, 500,
                HeadTag.Source.MANUAL, 1));
        assertEquals(1000 - 280, tracked.frames().get(80).pathPx().x(150), 1e-6, "proximity took the tail");

        HeadTracker.Result checked = RunCheck.apply(tracked, FPS);

        for (int i = 80; i < 140; i++) {
            assertEquals(1000 - 280, checked.frames().get(i).pathPx().x(0), 1e-6, "head of frame " + i);
            assertEquals(Decision.REORIENTED, checked.decisions().get(i));
        }
        for (int i = 0; i < 60; i++) {
            assertEquals(1000, checked.frames().get(i).pathPx().x(0), 1e-6, "tagged run kept, frame " + i);
        }
    }

    @Test
    void windowedWaveCueFavoursTheLongerForwardStretchOverABriefReversal() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 120; i++) {
            double t = i / FPS;
            double shapeTime = i < 80 ? t : 8 - (t - 8);
            frames.add(new CentreLineFrame(i, t, FrameStatus.OK, WORM.at(shapeTime, SyntheticWorm.uniform(150))));
        }

        MotionCue cue = MotionCue.of(frames, FPS);

        assertTrue(cue.wave() > 0.2, "wave cue " + cue.wave());
        assertTrue(cue.score() > 0);
    }
}
