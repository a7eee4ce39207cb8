package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.StageMode;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.io.StageLog;

/** {@code analyze --stage-motion auto}: measured when the background moves one way, not otherwise; a stage log read instead. */
class StageTrackingTest {
    private static final double FPS = 10;
    private static final AnalyzerConfig.Stage AUTO = new AnalyzerConfig.Stage(StageMode.AUTO, 10, 0.05, 2.0, 10.0, 256);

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

    /**
     * A band-limited texture (a sum of 80 plane waves of 4–40 px wavelength; exact at any real
     * offset) seen from plate offset (ox, oy): sub-pixel camera steps can be made without resampling.
     */
    private static GrayImage smoothPlate(double ox, double oy) {
        SplittableRandom r = new SplittableRandom(17);
        double[][] waves = new double[80][];
        for (int i = 0; i < waves.length; i++) {
            double k = 2 * Math.PI / (4 + 36 * r.nextDouble());
            double a = 2 * Math.PI * r.nextDouble();
            waves[i] = new double[] {k * Math.cos(a), k * Math.sin(a), 2 * Math.PI * r.nextDouble()};
        }
        byte[] p = new byte[160 * 120];
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 160; x++) {
                double v = 0;
                for (double[] w : waves) {
                    v += Math.cos(w[0] * (x + ox) + w[1] * (y + oy) + w[2]);
                }
                p[y * 160 + x] = (byte) Math.round(160 + 6 * v);
            }
        }
        return GrayImage.of(160, 120, p);
    }

    /**
     * The camera moves by (0.37, −0.23) px a frame for 300 frames: the plate positions do not drift
     * from the truth by more than 1 px. Summing frame-to-frame shifts, each with its own sub-pixel
     * bias, drifted by several px here.
     */
    @Test
    void subPixelStepsDoNotAddUpToADrift() {
        StageTracking t = new StageTracking(AUTO.withMode(StageMode.ON), null);
        double worst = 0;
        for (int i = 0; i < 300; i++) {
            double[] at = t.next(i, i / FPS, smoothPlate(0.37 * i, -0.23 * i), null);
            worst = Math.max(worst, Math.hypot(at[0] - 0.37 * i, at[1] + 0.23 * i));
        }
        assertTrue(worst <= 1.0, "drift up to " + worst + " px; " + t.note());
        System.out.printf("stage positions over 300 sub-pixel steps: worst drift %.3f px%n", worst);
    }

    @Test
    void aPlateSlidingOneWayIsMeasuredWithoutBeingAsked() {
        StageTracking t = new StageTracking(AUTO, null);
        double[] last = null;
        for (int i = 0; i < 30; i++) {
            last = t.next(i, i / FPS, plate(3 * i, i), null);
        }
        assertTrue(t.measured(), t.note());
        assertNotNull(last, "still measured after the probe");
        assertEquals(87, last[0], 1.5, "frame 29 shows the plate from x = 87: plate = image + stage");
        assertEquals(29, last[1], 1.5);
        assertTrue(t.note().startsWith("stage motion measured (auto"), t.note());
    }

    @Test
    void aStillPlateIsNotMeasuredPastTheProbe() {
        StageTracking t = new StageTracking(AUTO, null);
        for (int i = 0; i < 20; i++) {
            t.next(i, i / FPS, plate(0, 0), null);
        }
        assertNull(t.next((int) (2.0 * FPS), 2.0, plate(0, 0), null));
        assertFalse(t.measured());
        assertTrue(t.note().startsWith("stage motion not measured (auto"), t.note());
    }

    @Test
    void aBackgroundWithoutTextureIsNotTakenForACameraMoving() {
        StageTracking t = new StageTracking(AUTO, null);
        for (int i = 0; i < 25; i++) {
            t.next(i, i / FPS, blank(i), null);
        }
        assertFalse(t.measured(), t.note());
    }

    @Test
    void imagesOfDifferentSizesAreNotMeasuredInAuto() {
        StageTracking t = new StageTracking(AUTO, null);
        t.next(0, 0, plate(0, 0), null);
        assertNull(t.next(1, 0.1, GrayImage.of(10, 10, new byte[100]), null));
        assertFalse(t.measured());
        assertTrue(t.note().contains("images differ in size"), t.note());
    }

    @Test
    void aStageLogGivesThePositionsEvenOfABlankBackground(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("clip.stage.csv");
        Files.writeString(f, "frame,x_um,y_um\n0,100,50\n10,140,30\n");
        StageTracking t = new StageTracking(AUTO, StageLog.read(f, 2.0));
        assertArrayEquals(new double[] {0, 0}, t.next(0, 0, blank(0), null), 1e-12);
        assertArrayEquals(new double[] {10, -5}, t.next(5, 0.5, blank(5), null), 1e-12, "halfway, µm turned into px");
        assertArrayEquals(new double[] {20, -10}, t.next(10, 1.0, blank(10), null), 1e-12);
        assertTrue(t.measured());
        assertTrue(t.note().contains("stage log") && t.note().contains("2 rows by frame"), t.note());
        InputException e = assertThrows(InputException.class, () -> t.next(11, 1.1, blank(11), null));
        assertTrue(e.getMessage().contains("frame 11") && e.getMessage().contains(f.toString()), e.getMessage());
    }

    @Test
    void stageMotionOffIgnoresTheLog(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("clip.stage.csv");
        Files.writeString(f, "t_s,x_px,y_px\n0,0,0\n1,5,5\n");
        StageTracking t = new StageTracking(new AnalyzerConfig.Stage(StageMode.OFF, 10, 0.05, 2.0, 10.0, 256), StageLog.read(f, 1));
        assertNull(t.next(0, 0, blank(0), null));
        assertFalse(t.measured());
    }

    @Test
    void aBadStageLogIsOneLineNamingTheFileLineAndColumn(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("clip.stage.csv");
        Files.writeString(f, "frame,x_px,y_px\n0,1,1\n1,abc,2\n");
        InputException e = assertThrows(InputException.class, () -> StageLog.read(f, Double.NaN));
        assertTrue(e.getMessage().startsWith(f + ": line 3, column 2 (x_px)"), e.getMessage());
        Files.writeString(f, "frame,x_um,y_um\n0,1,1\n");
        e = assertThrows(InputException.class, () -> StageLog.read(f, Double.NaN));
        assertTrue(e.getMessage().contains("--um-per-px"), e.getMessage());
        Files.writeString(f, "frame,x_px,y_px\n3,1,1\n2,1,1\n");
        e = assertThrows(InputException.class, () -> StageLog.read(f, Double.NaN));
        assertTrue(e.getMessage().contains("line 3, column 1 (frame): 2 does not increase"), e.getMessage());
        Files.writeString(f, "time,x,y\n");
        e = assertThrows(InputException.class, () -> StageLog.read(f, Double.NaN));
        assertTrue(e.getMessage().contains("expected the header"), e.getMessage());
    }
}
