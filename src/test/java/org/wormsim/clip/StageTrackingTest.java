package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.StageMode;
import org.wormsim.base.GrayImage;

/** {@code analyze --stage-motion auto}: measured when the background moves one way, not otherwise. */
class StageTrackingTest {
    private static final double FPS = 10;
    private static final AnalyzerConfig.Stage AUTO = new AnalyzerConfig.Stage(StageMode.AUTO, 10, 0.05, 2.0, 10.0);

    /** 160×120 crop at plate offset (ox, oy) of a plate of dark and light specks on grey 170. */
    private static GrayImage plate(int ox, int oy) {
        byte[] p = new byte[160 * 120];
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 160; x++) {
                long h = new SplittableRandom(((x + ox) / 3) * 7919L + ((y + oy) / 3) * 104729L).nextLong();
                p[y * 160 + x] = (byte) (170 + (int) (h % 25));
            }
        }
        return GrayImage.of(160, 120, p);
    }

    private static GrayImage blank(long seed) {
        byte[] p = new byte[160 * 120];
        SplittableRandom r = new SplittableRandom(seed);
        for (int i = 0; i < p.length; i++) {
            p[i] = (byte) (r.nextInt(3) == 0 ? 1 : 0);
        }
        return GrayImage.of(160, 120, p);
    }

    @Test
    void aPlateSlidingOneWayIsMeasuredWithoutBeingAsked() {
        StageTracking t = new StageTracking(AUTO);
        double[] last = null;
        for (int i = 0; i < 30; i++) {
            last = t.next(i / FPS, plate(3 * i, i), null);
        }
        assertTrue(t.measured(), t.note());
        assertNotNull(last, "still measured after the probe");
        assertEquals(87, last[0], 1.5, "frame 29 shows the plate from x = 87: plate = image + stage");
        assertEquals(29, last[1], 1.5);
        assertTrue(t.note().startsWith("stage motion measured (auto"), t.note());
    }

    @Test
    void aStillPlateIsNotMeasuredPastTheProbe() {
        StageTracking t = new StageTracking(AUTO);
        for (int i = 0; i < 20; i++) {
            t.next(i / FPS, plate(0, 0), null);
        }
        assertNull(t.next(2.0, plate(0, 0), null));
        assertFalse(t.measured());
        assertTrue(t.note().startsWith("stage motion not measured (auto"), t.note());
    }

    @Test
    void aBackgroundWithoutTextureIsNotTakenForACameraMoving() {
        StageTracking t = new StageTracking(AUTO);
        for (int i = 0; i < 25; i++) {
            t.next(i / FPS, blank(i), null);
        }
        assertFalse(t.measured(), t.note());
    }

    @Test
    void imagesOfDifferentSizesAreNotMeasuredInAuto() {
        StageTracking t = new StageTracking(AUTO);
        t.next(0, plate(0, 0), null);
        assertNull(t.next(0.1, GrayImage.of(10, 10, new byte[100]), null));
        assertFalse(t.measured());
        assertTrue(t.note().contains("images differ in size"), t.note());
    }
}
