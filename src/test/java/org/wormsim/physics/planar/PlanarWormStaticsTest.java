package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.model.BodyState;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Muscles;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;

class PlanarWormStaticsTest {
    private static final int JOINTS = 24;

    @Test
    void startsStraightAlongXHeadTowardPlusXCentredOnTheOriginAtBoxHeights() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        try (PlanarWorm w = new PlanarWorm(c)) {
            BodyState s = w.snapshot();
            assertEquals(500, s.point(0, 0), 1e-9);
            assertEquals(-500, s.point(25, 0), 1e-9);
            assertEquals(24, s.point(0, 2), 1e-12);
            assertEquals(26, s.point(1, 2), 1e-12); // joint 1 between r = 24 and r = 28
            for (int k = 0; k < JOINTS; k++) {
                assertEquals(500 - c.body().jointPositionUm(k), s.point(k + 1, 0), 1e-9);
                assertEquals(0, s.point(k + 1, 1), 1e-12);
            }
            // half turn about z: body x (head → tail) points to world −x
            assertEquals(0, s.pose(0, 3), 1e-12);
            assertEquals(1, s.pose(0, 6), 1e-12);
            assertEquals(40, s.pose(10, 2), 1e-12);
        }
    }

    @Test
    void straightRelaxedWormStaysPut() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        try (PlanarWorm w = new PlanarWorm(c)) {
            BodyState s0 = w.snapshot();
            MuscleActivations relaxed = MuscleActivations.relaxed(JOINTS);
            for (int i = 0; i < 400; i++) {
                w.step(relaxed);
            }
            BodyState s = w.snapshot();
            assertEquals(1.0, s.timeS(), 1e-12);
            for (int i = 0; i < 26; i++) {
                assertEquals(s0.point(i, 0), s.point(i, 0), 1e-9);
                assertEquals(s0.point(i, 1), s.point(i, 1), 1e-9);
            }
            for (int k = 0; k < JOINTS; k++) {
                assertEquals(0, s.dvAngle(k), 1e-12);
            }
        }
    }

    /**
     * Without friction nothing holds the body, so a fully active ventral pair settles exactly where
     * M + S + P = 0: 2 cos30°·(sθ + F_max) = 0.8 k_s θ + k_p with s = 0.5 k_s − F_max/θ_max, i.e.
     * θ* = (2cos30° F_max − k_p) / (0.8 k_s − 2cos30° s) ≈ 0.28209 rad; the other joints relax to 0.
     */
    @Test
    void constantVentralTorqueWithoutFrictionSettlesAtTheHandComputedEquilibrium() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS, 0, 0);
        Muscles m = c.muscles();
        double u = 2 * Math.cos(Math.toRadians(30));
        double s = 0.5 * m.cuticleStiffnessNmPerRad() - m.fMaxNm() / m.thetaMaxRad();
        double expected = (u * m.fMaxNm() - m.pressureNm()) / (0.8 * m.cuticleStiffnessNmPerRad() - u * s);
        assertEquals(0.28209, expected, 1e-5);
        int joint = 11;
        try (PlanarWorm w = new PlanarWorm(c)) {
            MuscleActivations a = PlanarTestWorms.side(JOINTS, joint, true, 1.0);
            for (int i = 0; i < 400; i++) {
                w.step(a);
            }
            BodyState st = w.snapshot();
            assertEquals(expected, st.dvAngle(joint), 1e-9);
            assertEquals(0, st.dvRate(joint), 1e-6);
            for (int k = 0; k < JOINTS; k++) {
                if (k != joint) {
                    assertEquals(0, st.dvAngle(k), 1e-9, "joint " + (k + 1));
                }
            }
        }
    }

    /** Positive D/V torque increases θ_dv, and positive θ_dv turns the posterior segment counter-clockwise. */
    @Test
    void ventralTorqueOnTheAgarBendsTheHeadJointPositiveAndCounterClockwise() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        try (PlanarWorm w = new PlanarWorm(c)) {
            MuscleActivations a = PlanarTestWorms.side(JOINTS, 0, true, 1.0);
            for (int i = 0; i < 400; i++) {
                w.step(a);
            }
            BodyState s = w.snapshot();
            double theta = s.dvAngle(0);
            assertTrue(theta > 0.05, "head joint bend " + theta);
            double phi1 = 2 * Math.atan2(s.pose(0, 6), s.pose(0, 3));
            double phi2 = 2 * Math.atan2(s.pose(1, 6), s.pose(1, 3));
            assertEquals(theta, Math.IEEEremainder(phi2 - phi1, 2 * Math.PI), 1e-9);
            // friction holds the rest of the body: far joints stay nearly straight
            assertEquals(0, s.dvAngle(12), 1e-3);
            // Coulomb friction may stop the bend short of the free equilibrium, never beyond it
            JointTorqueModel tm = new JointTorqueModel(c.muscles());
            assertTrue(tm.elastic(a, 0, theta, 0).dv() >= -1e-15, "bend past the elastic equilibrium");
        }
    }

    @Test
    void rejectsLeftRightAsymmetricActivations() {
        double[] v = new double[JOINTS * 4];
        v[5 * 4 + Muscle.MVL.ordinal()] = 0.5;
        MuscleActivations oneSide = MuscleActivations.of(v);
        try (PlanarWorm w = new PlanarWorm(PlanarTestWorms.config(PlanarTestWorms.STEP_MS))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> w.step(oneSide));
            assertTrue(e.getMessage().contains("joint 6"), e.getMessage());
        }
    }

    @Test
    void refusesToStepAfterClose() {
        PlanarWorm w = new PlanarWorm(PlanarTestWorms.config(PlanarTestWorms.STEP_MS));
        w.close();
        assertThrows(IllegalStateException.class, () -> w.step(MuscleActivations.relaxed(JOINTS)));
    }
}
