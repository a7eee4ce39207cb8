package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Muscles;

class JointTorqueModelTest {
    private static final double KS = 10e-12;
    private static final double FMAX = 2.5e-12;
    private static final double THETA_MAX = Math.PI / 10;
    private final Muscles params = ModelConfigs.defaults().muscles();
    private final JointTorqueModel model = new JointTorqueModel(params);

    private static MuscleActivations only(int joints, int joint, double a, Muscle... cells) {
        double[] v = new double[joints * 4];
        for (Muscle m : cells) {
            v[joint * 4 + m.ordinal()] = a;
        }
        return MuscleActivations.of(v);
    }

    @Test
    void defaultsAreTheTable2Values() {
        assertEquals(FMAX, params.fMaxNm(), 1e-24);
        assertEquals(KS, params.cuticleStiffnessNmPerRad(), 1e-24);
        assertEquals(0.2e-12, params.dampingNmsPerRad(), 1e-24);
        assertEquals(0.63e-12, params.pressureNm(), 0.005e-12);
        assertEquals(THETA_MAX, params.thetaMaxRad(), 1e-15);
    }

    @Test
    void hillForceIsFmaxAtRestAndHalfKsThetaMaxAtThetaMax() {
        assertEquals(FMAX, model.cellForce(0), 1e-25);
        // F(θ) = (0.5 ks − Fmax/θmax) θ + Fmax, so F(θmax) = 0.5 ks θmax.
        assertEquals(0.5 * KS * THETA_MAX, model.cellForce(THETA_MAX), 1e-25);
        assertEquals((0.5 * KS - FMAX / THETA_MAX) * 0.1 + FMAX, model.cellForce(0.1), 1e-25);
    }

    @Test
    void twoFullyActiveCellsOfOneSideBalanceSpringAndPressureAtThetaMax() {
        double pair = 2 * model.cellForce(THETA_MAX);
        double restoring = -model.spring(THETA_MAX, 0).dv() - model.pressure(THETA_MAX, 0).dv();
        assertEquals(KS * THETA_MAX, pair, 1e-25);
        assertEquals(0.8 * KS * THETA_MAX + 0.2 * KS * THETA_MAX, restoring, 1e-24);
        assertEquals(pair, restoring, 1e-24);
    }

    @Test
    void ventralPairPullsPureDvScaledByCos30() {
        MuscleActivations a = only(24, 3, 1.0, Muscle.MVL, Muscle.MVR);
        Torque m = model.muscle(a, 3, 0.05, 0);
        assertEquals(2 * model.cellForce(0.05) * Math.cos(Math.toRadians(30)), m.dv(), 1e-25);
        assertEquals(0, m.lr(), 1e-30);
        Torque dorsal = model.muscle(only(24, 3, 1.0, Muscle.MDL, Muscle.MDR), 3, 0.05, 0);
        assertEquals(-m.dv(), dorsal.dv(), 1e-25);
    }

    @Test
    void oneCellAlonePullsAlongItsThirtyDegreeDirection() {
        double f = model.cellForce(0.0);
        Torque mvr = model.muscle(only(24, 0, 0.5, Muscle.MVR), 0, 0, 0);
        assertEquals(0.5 * f * Math.cos(Math.PI / 6), mvr.dv(), 1e-25);
        assertEquals(0.5 * f * Math.sin(Math.PI / 6), mvr.lr(), 1e-25);
        Torque mdl = model.muscle(only(24, 0, 0.5, Muscle.MDL), 0, 0, 0);
        assertEquals(-mvr.dv(), mdl.dv(), 1e-25);
        assertEquals(-mvr.lr(), mdl.lr(), 1e-25);
    }

    @Test
    void pressurePointsTowardStraightWithConstantMagnitude() {
        Torque p = model.pressure(0.2, -0.1);
        assertEquals(params.pressureNm(), p.magnitude(), 1e-25);
        assertTrue(p.dv() < 0 && p.lr() > 0);
        assertEquals(-0.2 / Math.hypot(0.2, 0.1), p.dv() / p.magnitude(), 1e-12);
        Torque far = model.pressure(1.0, 0);
        assertEquals(-params.pressureNm(), far.dv(), 1e-25);
    }

    @Test
    void pressureFadesLinearlyToZeroInsideSmoothingBand() {
        double eps = params.pressureSmoothingRad();
        assertEquals(0, model.pressure(0, 0).magnitude());
        assertEquals(params.pressureNm() * 0.5, model.pressure(eps / 2, 0).magnitude(), 1e-25);
    }

    @Test
    void springIsLinearWithEightTenthsOfKs() {
        Torque s = model.spring(0.1, -0.2);
        assertEquals(-0.8 * KS * 0.1, s.dv(), 1e-25);
        assertEquals(0.8 * KS * 0.2, s.lr(), 1e-25);
    }

    @Test
    void dampingOpposesMotion() {
        Torque d = model.damping(2.0, -3.0);
        assertEquals(-0.2e-12 * 2.0, d.dv(), 1e-25);
        assertEquals(0.2e-12 * 3.0, d.lr(), 1e-25);
    }

    @Test
    void totalIsTheSumOfTheFourParts() {
        MuscleActivations a = only(24, 5, 0.7, Muscle.MVL, Muscle.MVR);
        Torque t = model.total(a, 5, 0.12, 0.01, 0.5, -0.2);
        Torque sum = model.muscle(a, 5, 0.12, 0.01).plus(model.spring(0.12, 0.01))
                .plus(model.pressure(0.12, 0.01)).plus(model.damping(0.5, -0.2));
        assertEquals(sum.dv(), t.dv(), 1e-27);
        assertEquals(sum.lr(), t.lr(), 1e-27);
    }
}
