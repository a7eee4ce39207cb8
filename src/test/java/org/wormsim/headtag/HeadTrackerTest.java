package org.wormsim.headtag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.headtag.HeadTracker.Decision;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

class HeadTrackerTest {
    /** A 300 px worm crawling along +x, head at x = 400 + 5 i, with a gentle wave. */
    private static Spine worm(int i, boolean headFirst) {
        int n = 60;
        double[] xy = new double[2 * n];
        double head = 400 + 5 * i;
        for (int k = 0; k < n; k++) {
            double x = head - 300.0 * k / (n - 1);
            xy[2 * k] = x;
            xy[2 * k + 1] = 200 + 30 * Math.sin(2 * Math.PI * (x / 200));
        }
        Spine s = Spine.of(xy);
        return headFirst ? s : s.reversed();
    }

    private static CentreLineFrame ok(int i, Spine s) {
        return new CentreLineFrame(i, i / 5.0, FrameStatus.OK, s);
    }

    private static void assertHeadAt(CentreLineFrame f, int i) {
        assertEquals(400 + 5 * i, f.pathPx().x(0), 1e-9, "head of frame " + i);
    }

    @Test
    void keepsTheHeadWhenThePathOrderFlipsEveryFewFrames() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            frames.add(ok(i, worm(i, (i / 3) % 2 == 0)));
        }
        HeadTag tag = new HeadTag(0, 402, 199, HeadTag.Source.MANUAL, 1);

        HeadTracker.Result r = new HeadTracker().track(frames, tag);

        for (int i = 0; i < 40; i++) {
            assertHeadAt(r.frames().get(i), i);
        }
        assertEquals(Decision.REACQUIRED, r.decisions().get(0));
        assertEquals(39, r.count(Decision.TRACKED));
    }

    @Test
    void reacquiresTheHeadAfterAGapWithinTheLargestJump() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            boolean gap = i >= 10 && i < 18;
            frames.add(gap ? new CentreLineFrame(i, i / 5.0, FrameStatus.NO_WORM, null) : ok(i, worm(i, i % 2 == 0)));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(0, 400, 200, HeadTag.Source.MANUAL, 1));

        assertEquals(Decision.NO_PATH, r.decisions().get(12));
        assertEquals(Decision.REACQUIRED, r.decisions().get(18));
        for (int i = 18; i < 30; i++) {
            assertHeadAt(r.frames().get(i), i);
        }
    }

    @Test
    void flagsFramesWhereTheHeadJumpedTooFarOrBothEndsAreEquallyNear() {
        List<CentreLineFrame> frames = new ArrayList<>();
        frames.add(ok(0, worm(0, true)));
        frames.add(ok(1, worm(30, false)));
        double[] ring = new double[2 * 40];
        for (int k = 0; k < 40; k++) {
            double a = 0.25 + (2 * Math.PI - 0.5) * k / 39;
            ring[2 * k] = 380 + 20 * Math.cos(a);
            ring[2 * k + 1] = 200 + 20 * Math.sin(a);
        }
        frames.add(ok(2, Spine.of(ring)));
        frames.add(ok(3, worm(3, false)));

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(0, 400, 200, HeadTag.Source.MANUAL, 1));

        assertEquals(Decision.UNDECIDED, r.decisions().get(1), "head 150 px away is beyond 0.3 L");
        assertEquals(Decision.UNDECIDED, r.decisions().get(2), "both ends near the head");
        assertEquals(FrameStatus.HEAD_UNKNOWN, r.frames().get(2).status());
        assertNull(r.frames().get(2).pathPx());
        assertEquals(Decision.REACQUIRED, r.decisions().get(3));
        assertHeadAt(r.frames().get(3), 3);
    }

    @Test
    void tracksBackwardFromATagOnALaterFrame() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 20; i++) {
            frames.add(ok(i, worm(i, i % 4 < 2)));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(10, 450, 200, HeadTag.Source.AUTO, 0.8));

        for (int i = 0; i < 20; i++) {
            assertHeadAt(r.frames().get(i), i);
        }
    }

    /**
     * A 300 px worm whose head moves along +x as {@link #worm}, its body an arc behind the head
     * bent through {@code turns} · 360°: 0 straight, 5/6 a coil whose tail lies ahead of the head.
     */
    private static Spine arc(int i, double turns) {
        int n = 60;
        double[] xy = new double[2 * n];
        double kappa = 2 * Math.PI * turns / 300;
        for (int k = 0; k < n; k++) {
            double s = 300.0 * k / (n - 1);
            xy[2 * k] = 400 + 5 * i - (kappa == 0 ? s : Math.sin(kappa * s) / kappa);
            xy[2 * k + 1] = 200 - (kappa == 0 ? 0 : (1 - Math.cos(kappa * s)) / kappa);
        }
        return Spine.of(xy);
    }

    /**
     * The pose fit writes a coil in the end order of the clean frame before it (frame 14, head
     * first); head and tail lie together in the closed coil, so proximity alone could not tell them
     * apart; the clean frames around it come in either order.
     */
    @Test
    void carriesTheHeadThroughTwentyCoiledFramesSoTheEndThatLeavesTheCoilIsTheEndThatEntered() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            double turns = i < 10 || i >= 40 ? 0 : i < 15 ? (i - 9) / 6.0 : i < 35 ? 1 : (40 - i) / 6.0;
            boolean coiled = i >= 15 && i < 35;
            boolean headFirst = coiled || i % 7 < 4;
            Spine s = headFirst ? arc(i, turns) : arc(i, turns).reversed();
            frames.add(coiled ? CentreLineFrame.without(i, i / 5.0, FrameStatus.LOOP).fitted(s, 0.05 + i / 1000.0) : ok(i, s));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(0, 401, 199, HeadTag.Source.MANUAL, 1));

        for (int i = 0; i < 50; i++) {
            CentreLineFrame f = r.frames().get(i);
            assertHeadAt(f, i);
            assertEquals(i >= 15 && i < 35 ? FrameStatus.COILED : FrameStatus.OK, f.status(), "frame " + i);
        }
        assertEquals(49, r.count(Decision.TRACKED), "one clear decision after another, through the coil");
        assertEquals(List.of(new HeadTracker.Run(0, 34, true), new HeadTracker.Run(35, 49, false)), r.runs(),
                "a new run after the coil, for RunCheck to judge on its own");
        assertEquals(0.07, r.frames().get(20).residual(), 1e-12, "a reversed coiled frame keeps its residual");
        assertEquals(r.frames(), RunCheck.apply(r, 5).frames(), "the tagged run stays as tracked");
    }

    /**
     * A bend of five sixths of a circle, fitted (as a clean path with a thin end would be): its
     * ends stay a radius apart, so in every coiled frame proximity is clear and chooses the fit's
     * end order. Nothing there could have swapped the ends, and the run goes on through it.
     */
    @Test
    void aFittedStretchWhoseEndsStayApartDoesNotStartANewRun() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            double turns = i < 10 || i >= 40 ? 0 : i < 15 ? (i - 9) / 6.0 * 5 / 6 : i < 35 ? 5 / 6.0 : (40 - i) / 6.0 * 5 / 6;
            boolean coiled = i >= 15 && i < 35;
            Spine s = coiled || i % 7 < 4 ? arc(i, turns) : arc(i, turns).reversed();
            frames.add(coiled ? CentreLineFrame.without(i, i / 5.0, FrameStatus.LOOP).fitted(s, 0.05) : ok(i, s));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(0, 401, 199, HeadTag.Source.MANUAL, 1));

        for (int i = 0; i < 50; i++) {
            assertHeadAt(r.frames().get(i), i);
        }
        assertEquals(List.of(new HeadTracker.Run(0, 49, true)), r.runs());
    }

    /**
     * Six frames in the middle of a tight coil (tail 30 px from the head) are rejected by the pose
     * fit (unresolved, no line), and its fitted lines up to them stop 15 px short of the head tip,
     * as fits do: from the last head seen, proximity cannot tell the ends apart after the rejected
     * frames. The fit carries the coil's end order across the frames it rejects, so the tracker
     * takes the next coiled frame from the one decided before them.
     */
    @Test
    void carriesTheHeadAcrossACoilsUnresolvedFrames() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 50; i++) {
            double turns = i < 10 || i >= 42 ? 0 : i < 15 ? (i - 9) / 6.0 * 0.95 : i < 37 ? 0.95 : (42 - i) / 6.0 * 0.95;
            boolean coiled = i >= 15 && i < 35;
            boolean rejected = i >= 24 && i < 30;
            boolean headFirst = coiled || i % 7 < 4;
            Spine s = headFirst ? arc(i, turns) : arc(i, turns).reversed();
            CentreLineFrame loop = CentreLineFrame.without(i, i / 5.0, FrameStatus.LOOP);
            frames.add(rejected ? loop.fitted(null, 0.5) : coiled ? loop.fitted(i < 24 ? shortOfTheHead(s, 3) : s, 0.05) : ok(i, s));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(0, 401, 199, HeadTag.Source.MANUAL, 1));

        for (int i = 0; i < 50; i++) {
            CentreLineFrame f = r.frames().get(i);
            if (i >= 24 && i < 30) {
                assertEquals(FrameStatus.UNRESOLVED, f.status(), "frame " + i);
                continue;
            }
            assertNotEquals(Decision.UNDECIDED, r.decisions().get(i), "frame " + i);
            if (i >= 15 && i < 24) {
                assertEquals(arc(i, 0.95).x(3), f.pathPx().x(0), 1e-9, "fitted head of frame " + i);
            } else {
                assertHeadAt(f, i);
            }
        }
    }

    /**
     * A clip that starts in a tight coil (tail 30 px from the head) and is tagged, as {@code tag}
     * does by default, on its first ok frame: the backward fits wrote the coil in that frame's end
     * order (here tail first), so tracking backward from the tag the coiled frames take the tagged
     * frame's orientation, although their lines stop short of the head tip where proximity cannot
     * tell the ends apart.
     */
    @Test
    void aClipThatStartsCoiledTakesTheEndOrderOfTheTaggedFrameAfterTheCoil() {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            double turns = i < 26 ? 0.95 : Math.max(0, 0.95 - (i - 25) / 6.0);
            Spine s = arc(i, turns);
            frames.add(i < 20 ? CentreLineFrame.without(i, i / 5.0, FrameStatus.LOOP).fitted(shortOfTheHead(s, 3).reversed(), 0.05)
                    : ok(i, i == 20 || i % 7 < 4 ? s.reversed() : s));
        }

        HeadTracker.Result r = new HeadTracker().track(frames, new HeadTag(20, 500, 200, HeadTag.Source.MANUAL, 1));

        for (int i = 0; i < 40; i++) {
            CentreLineFrame f = r.frames().get(i);
            assertNotEquals(Decision.UNDECIDED, r.decisions().get(i), "frame " + i);
            assertEquals(i < 20 ? arc(i, 0.95).x(3) : 400 + 5 * i, f.pathPx().x(0), 1e-9, "head of frame " + i);
        }
    }

    /** {@code s} without its first {@code k} points. */
    private static Spine shortOfTheHead(Spine s, int k) {
        double[] xy = new double[2 * (s.size() - k)];
        for (int i = k; i < s.size(); i++) {
            xy[2 * (i - k)] = s.x(i);
            xy[2 * (i - k) + 1] = s.y(i);
        }
        return Spine.of(xy);
    }
}
