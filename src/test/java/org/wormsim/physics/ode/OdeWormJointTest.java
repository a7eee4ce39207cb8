package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.BodyState;
import org.wormsim.model.Friction;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;

/** Joint sign conventions and the implicit spring–damper against the torque model of docs/MODEL.md §2. */
class OdeWormJointTest {
    private static final int J = 11; // joint J12, mid-body

    private static MuscleActivations only(int joint, Muscle... rows) {
        WormConfig c = OdeReference.config();
        double[] a = new double[4 * c.body().jointCount()];
        for (Muscle m : rows) {
            a[4 * joint + m.ordinal()] = 1;
        }
        return MuscleActivations.of(a);
    }

    private static BodyState settle(WormConfig config, MuscleActivations a, double seconds) {
        try (OdeWorm w = new OdeWorm(config)) {
            long n = Math.round(seconds / config.numerics().stepS());
            for (long i = 0; i < n; i++) {
                w.step(a);
            }
            return w.snapshot();
        }
    }

    private static WormConfig frictionless() {
        WormConfig c = OdeReference.config();
        return c.withEnvironment(c.environment().withLaw(AgarLaw.COULOMB).withFriction(new Friction(0, 0)));
    }

    @Test
    void positiveDorsoVentralTorqueBendsJointPositive() {
        MuscleActivations ventral = only(J, Muscle.MVL, Muscle.MVR);
        assertTrue(new JointTorqueModel(frictionless().muscles()).elastic(ventral, J, 0.05, 0).dv() > 0);
        BodyState s = settle(frictionless(), ventral, 0.3);
        assertTrue(s.dvAngle(J) > 0.1, "θ_dv = " + s.dvAngle(J));
        assertEquals(0, s.lrAngle(J), 1e-3);
        for (int k = 0; k < s.jointCount(); k++) {
            if (k != J) {
                assertEquals(0, s.dvAngle(k), 2e-3, "joint " + (k + 1));
            }
        }
        // the same sign on the agar, where friction holds the body back
        assertTrue(settle(OdeReference.config(), ventral, 0.3).dvAngle(J) > 0);
        assertTrue(settle(frictionless(), only(J, Muscle.MDL, Muscle.MDR), 0.3).dvAngle(J) < -0.1);
    }

    @Test
    void positiveDorsoVentralBendTurnsTheTailCounterclockwise() {
        BodyState s = settle(frictionless(), only(J, Muscle.MVL, Muscle.MVR), 0.3);
        // body x points head → tail; a positive bend turns S13's axis counterclockwise about +z
        double ax = s.point(J + 2, 0) - s.point(J + 1, 0);
        double ay = s.point(J + 2, 1) - s.point(J + 1, 1);
        double bx = s.point(J + 1, 0) - s.point(J, 0);
        double by = s.point(J + 1, 1) - s.point(J, 1);
        assertTrue(bx * ay - by * ax > 0);
    }

    @Test
    void freeJointSettlesAtTheTorqueBalance() {
        WormConfig c = frictionless();
        JointTorqueModel m = new JointTorqueModel(c.muscles());
        MuscleActivations ventral = only(J, Muscle.MVL, Muscle.MVR);
        // bisect τ(θ) = 0
        double lo = 0.01;
        double hi = 1;
        for (int i = 0; i < 60; i++) {
            double mid = 0.5 * (lo + hi);
            if (m.elastic(ventral, J, mid, 0).dv() > 0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        BodyState s = settle(c, ventral, 0.5);
        assertEquals(lo, s.dvAngle(J), 0.01 * lo);
        assertEquals(0, s.dvRate(J), 0.01);
    }

    /**
     * Nearly weightless (the least gravity a model takes, 10⁻³ of Earth's) as well as
     * frictionless: a lifted segment of a loaded chain rests on the agar contacts of one diagonal
     * of each box (AgarContacts), an uneven support that would itself turn the lifted segment;
     * without its weight only the joint acts.
     */
    @Test
    void rightMusclesBendLeftRightAxisPositive() {
        MuscleActivations right = only(J, Muscle.MDR, Muscle.MVR);
        WormConfig weightless = frictionless().withEnvironment(frictionless().environment().withGravity(0.01));
        assertTrue(new JointTorqueModel(weightless.muscles()).elastic(right, J, 0, 0.05).lr() > 0);
        BodyState s = settle(weightless, right, 0.2);
        assertTrue(s.lrAngle(J) > 0.02, "θ_lr = " + s.lrAngle(J));
        assertEquals(0, s.dvAngle(J), 1e-3);
        // positive θ_lr turns the posterior segment up relative to the anterior one
        double pitch13 = (s.point(J + 2, 2) - s.point(J + 1, 2)) / 40;
        double pitch12 = (s.point(J + 1, 2) - s.point(J, 2)) / 55;
        assertTrue(pitch13 - pitch12 > 0.02, "relative pitch " + (pitch13 - pitch12));
    }
}
