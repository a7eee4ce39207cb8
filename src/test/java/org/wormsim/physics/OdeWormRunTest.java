package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.control.CpgController;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/** Whole runs of the reference engine under the CPG: determinism, stability, locomotion. */
class OdeWormRunTest {
    private final WormConfig config = OdeReference.config();

    /** Runs the CPG for {@code seconds}, feeding every frame (50 ms) after {@code warmup} to the metrics. */
    private BodyState run(double seconds, double warmup, GaitMetrics metrics) {
        CpgController cpg = new CpgController(config.cpg());
        double h = config.numerics().stepS();
        long steps = Math.round(seconds / h);
        long perFrame = Math.max(1, Math.round(0.05 / h));
        try (OdeWorm w = new OdeWorm(config)) {
            MuscleActivations a = null;
            for (long s = 0; s < steps; s++) {
                if (s % config.numerics().stepsPerControl() == 0) {
                    a = cpg.update(w.timeS(), w.snapshot());
                }
                w.step(a);
                if (metrics != null && (s + 1) % perFrame == 0 && w.timeS() >= warmup) {
                    metrics.add(w.snapshot());
                }
            }
            return w.snapshot();
        }
    }

    @Test
    void sameConfigGivesBitIdenticalStates() {
        BodyState a = run(1.0, 0, null);
        BodyState b = run(1.0, 0, null);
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
     * with a body wave, amplitude and bend profile of the right kind (SPEC §10).
     */
    @Test
    void crawlsHeadFirstStablyUnderTheCpg() {
        GaitMetrics m = new GaitMetrics(config.body().lengthUm(), config.body().jointCount());
        BodyState end = run(8, 1.4, m);
        for (int i = 0; i < end.segmentCount(); i++) {
            double r = config.body().segment(i).radiusUm();
            assertEquals(r, end.pose(i, 2), 0.05 * r, "segment S" + (i + 1) + " rests on the agar");
        }
        assertTrue(m.forwardSpeed() > 50, "forward speed " + m.forwardSpeed() + " µm/s");
        assertTrue(m.amplitude() > 8 && m.amplitude() < 35, "amplitude " + m.amplitude() + " %");
        assertEquals(0.30, m.frequency(), 0.05, "body-wave frequency follows the CPG");
        assertTrue(m.meanBend(10) > 0.1, "mid-body bends (≈ 0.2–0.25 rad measured)");
        assertTrue(m.meanBend(10) > m.meanBend(22), "bend falls toward the tail");
    }

    @Test
    void closedWorldRefusesToStep() {
        OdeWorm w = new OdeWorm(config);
        w.close();
        w.close();
        assertThrows(IllegalStateException.class, () -> w.step(MuscleActivations.relaxed(24)));
    }
}
