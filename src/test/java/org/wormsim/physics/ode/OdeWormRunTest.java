package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.control.CpgController;
import org.wormsim.features.ClipFeatures;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineGait;
import org.wormsim.physics.WatchedEngine;

/** Whole runs of the reference engine under the CPG: determinism, stability, locomotion. */
class OdeWormRunTest {
    private final WormConfig config = OdeReference.config();

    /** Runs the CPG for {@code seconds} and returns the final state. */
    private BodyState run(double seconds) {
        CpgController cpg = new CpgController(config.cpg());
        long steps = Math.round(seconds / config.numerics().stepS());
        try (OdeWorm w = new OdeWorm(config)) {
            MuscleActivations a = null;
            for (long s = 0; s < steps; s++) {
                if (s % config.numerics().stepsPerControl() == 0) {
                    a = cpg.update(w.timeS(), w.snapshot());
                }
                w.step(a);
            }
            return w.snapshot();
        }
    }

    @Test
    void sameConfigGivesBitIdenticalStates() {
        BodyState a = run(1.0);
        BodyState b = run(1.0);
        assertEquals(a.timeS(), b.timeS());
        for (int i = 0; i <= a.segmentCount(); i++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(Double.doubleToRawLongBits(a.point(i, c)), Double.doubleToRawLongBits(b.point(i, c)));
            }
        }
        for (int i = 0; i < a.segmentCount(); i++) {
            for (int c = 0; c < 7; c++) {
                assertEquals(Double.doubleToRawLongBits(a.pose(i, c)), Double.doubleToRawLongBits(b.pose(i, c)));
            }
        }
        for (int k = 0; k < a.jointCount(); k++) {
            assertEquals(Double.doubleToRawLongBits(a.dvAngle(k)), Double.doubleToRawLongBits(b.dvAngle(k)));
            assertEquals(Double.doubleToRawLongBits(a.lrRate(k)), Double.doubleToRawLongBits(b.lrRate(k)));
        }
        assertTrue(Math.abs(a.dvAngle(0)) > 1e-3, "the head has started to bend");
    }

    /**
     * 8 s under the CPG, measured over the last two body-wave periods (6.6 s): the validation inside {@link OdeWorm#step} (finite state, joint gaps under
     * 1% of the shorter segment, segments on the plane) never fires, and the worm crawls head first
     * with a body wave, amplitude and bend profile of the right kind (docs/MODEL.md §6).
     */
    @Test
    void crawlsHeadFirstStablyUnderTheCpg() {
        BodyState[] end = new BodyState[1];
        EngineGait g = EngineGait.of(config, c -> new WatchedEngine<>(new OdeWorm(c), w -> { }, s -> end[0] = s), 8,
                1.4);
        ClipFeatures f = g.features();
        for (int i = 0; i < end[0].segmentCount(); i++) {
            double r = config.body().segment(i).radiusUm();
            assertEquals(r, end[0].pose(i, 2), 0.05 * r, "segment S" + (i + 1) + " rests on the agar");
        }
        assertTrue(f.meanForwardSpeedUmPerS() > 50, g.summary());
        assertTrue(f.amplitudePercent() > 8 && f.amplitudePercent() < 35, g.summary());
        assertEquals(0.30, f.frequencyHz(), 0.05, "body-wave frequency follows the CPG: " + g.summary());
        assertTrue(f.meanAbsBendRad(11) > 0.1, "mid-body bends (≈ 0.2–0.25 rad measured): " + g.summary());
        assertTrue(f.meanAbsBendRad(11) > f.meanAbsBendRad(23), "bend falls toward the tail: " + g.summary());
    }

    @Test
    void closedWorldRefusesToStep() {
        OdeWorm w = new OdeWorm(config);
        w.close();
        w.close();
        assertThrows(IllegalStateException.class, () -> w.step(MuscleActivations.relaxed(24)));
    }
}
