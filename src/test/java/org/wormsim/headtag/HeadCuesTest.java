package org.wormsim.headtag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

class HeadCuesTest {
    private static final double FPS = 10;
    private static final SyntheticWorm WORM = new SyntheticWorm(300, 20, 0.6, 0.4);

    /** The synthetic worm, head first, crawling forward (or, with {@code backward}, tail first), with end widths. */
    private static List<CentreLineFrame> crawl(boolean backward, double firstWidth, double lastWidth) {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 80; i++) {
            double t = (backward ? 80 - i : i) / FPS;
            frames.add(new CentreLineFrame(i, i / FPS, FrameStatus.OK, WORM.at(t, SyntheticWorm.uniform(150)), Double.NaN,
                    Double.NaN, firstWidth, lastWidth));
        }
        return frames;
    }

    /** A straight 100 px body whose first (or last) 10 px sweep ±0.5 rad at 0.5 Hz while the rest keeps still. */
    private static List<CentreLineFrame> sweeping(boolean firstEnd) {
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            double a = 0.5 * Math.sin(2 * Math.PI * 0.5 * i / FPS);
            double[] xy = new double[2 * 101];
            for (int k = 0; k <= 100; k++) {
                int fromEnd = firstEnd ? 10 - k : k - 90;
                double x = k;
                double y = 0;
                if (fromEnd > 0) {
                    int pivot = firstEnd ? 10 : 90;
                    x = pivot + (k - pivot) * Math.cos(a);
                    y = (k - pivot) * Math.sin(a);
                }
                xy[2 * k] = x;
                xy[2 * k + 1] = y;
            }
            frames.add(new CentreLineFrame(i, i / FPS, FrameStatus.OK, Spine.of(xy)));
        }
        return frames;
    }

    @Test
    void taperCueNamesTheBluntEndTheHead() {
        assertEquals(1, HeadCues.taper(crawl(false, 8, 4)), 1e-12);
        assertEquals(-1, HeadCues.taper(crawl(false, 4, 8)), 1e-12);
        assertTrue(Double.isNaN(HeadCues.taper(crawl(false, Double.NaN, Double.NaN))), "no widths, no cue");
    }

    @Test
    void swingCueNamesTheEndThatSwingsTheHead() {
        assertEquals(1, HeadCues.swing(sweeping(true)), 1e-9, "only the first end moves");
        assertEquals(-1, HeadCues.swing(sweeping(false)), 1e-9, "only the last end moves");
    }

    @Test
    void cuesThatAgreeGiveAHighConfidenceAndCuesThatDisagreeALowOne() {
        HeadCues agree = new HeadCues(0.6, 0.8, true, 0.3, 1);
        // S = (0.6 + 0.5·0.8 + 0.5·0.3 + 0.5·1) / 2.5 = 0.66; nothing against: confidence min(1, 1.32) = 1
        assertEquals(0.66, agree.score(), 1e-12);
        assertEquals(1, agree.confidence(), 1e-12);
        HeadCues disagree = new HeadCues(0.6, 0.8, true, -0.8, -1);
        // S = (0.6 + 0.4 − 0.4 − 0.5) / 2.5 = 0.04; against: (0.4 + 0.5) / (0.6 + 0.4 + 0.4 + 0.5)
        assertEquals(0.04, disagree.score(), 1e-12);
        assertEquals(0.08 * (1 - 0.9 / 1.9), disagree.confidence(), 1e-12);
        assertTrue(disagree.confidence() < AutoHead.PERSON_BELOW);
    }

    @Test
    void backwardCrawlingWithTheBluntEndFirstIsAReversalNotASwap() {
        assertFalse(RunCheck.swapped(crawl(true, 8, 4), FPS), "wave and motion say tail first, the shape says head");
        assertTrue(RunCheck.swapped(crawl(false, 4, 8), FPS), "the shape says tail first");
        assertTrue(RunCheck.swapped(crawl(true, Double.NaN, Double.NaN), FPS),
                "without a shape cue the direction cues decide, as for forward crawling");
        assertFalse(RunCheck.swapped(crawl(false, Double.NaN, Double.NaN), FPS));
    }
}
