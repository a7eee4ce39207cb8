package org.wormsim.model;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;

class BodyTest {
    private final Body body = ModelConfigs.defaults().body();

    @Test
    void defaultBodyHasTwentyFiveSegmentsOneMillimetreLong() {
        assertEquals(25, body.segmentCount());
        assertEquals(1000.0, body.lengthUm(), 1e-9);
    }

    @Test
    void segmentMassesSumToBodyMassAndFollowBoxVolume() {
        double sum = 0;
        for (int i = 0; i < body.segmentCount(); i++) {
            sum += body.segmentMassKg(i);
        }
        assertEquals(5e-9, sum, 1e-21);
        assertEquals(5_586_160, body.volumeUm3(), 1e-6);
        // docs/MODEL.md §1: segment 2 (10 x 28 x 28) weighs 2.81e-11 kg, segment 12 3.15e-10 kg.
        assertEquals(5e-9 * 4 * 28 * 28 * 10 / 5_586_160, body.segmentMassKg(1), 1e-22);
        assertEquals(2.81e-11, body.segmentMassKg(1), 0.005e-11);
        assertEquals(3.15e-10, body.segmentMassKg(11), 0.005e-10);
    }

    @Test
    void jointPositionsMatchSpec() {
        double[] expected = {50, 60, 75, 100, 120, 145, 165, 205, 235, 280, 310, 365, 405, 455, 495, 545, 600,
            640, 675, 725, 780, 810, 850, 900};
        assertEquals(expected.length, body.jointCount());
        for (int k = 0; k < expected.length; k++) {
            assertEquals(expected[k], body.jointPositionUm(k), 1e-9, "joint " + (k + 1));
        }
    }

    @Test
    void pointFractionsRunFromHeadTipToTailTip() {
        double[] f = body.pointFractions();
        assertEquals(26, f.length);
        assertEquals(0.0, f[0]);
        assertEquals(0.05, f[1], 1e-12);
        assertEquals(0.9, f[24], 1e-12);
        assertEquals(1.0, f[25]);
    }
}
