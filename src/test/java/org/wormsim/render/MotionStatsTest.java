package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.io.ConfigLoader;
import org.wormsim.model.Body;

class MotionStatsTest {
    private final Body body = ConfigLoader.model().defaults().body();

    @Test
    void speedAndFrequencyOfAKinematicWave() {
        WavePhysics w = WavePhysics.wave(body, 0.3, 0.3, 0.65, 160, 0.01);
        MotionStats m = new MotionStats(2.0, 12);
        for (int i = 0; i <= 1000; i++) {
            m.add(w.snapshot());
            w.step(null);
        }
        assertEquals(160, m.speedUmPerS(), 1.0);
        assertEquals(0.3, m.frequencyHz(), 0.01);
    }

    @Test
    void jitterAroundStraightIsNoWave() {
        MotionStats m = new MotionStats(2.0, 0);
        for (int i = 0; i < 200; i++) {
            double[] a = new double[body.jointCount()];
            a[0] = (i % 2 == 0 ? 1 : -1) * 0.01;
            m.add(FlatPose.of(body, i * 0.01, a, new double[body.jointCount()], 0));
        }
        assertTrue(Double.isNaN(m.frequencyHz()));
    }
}
