package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.ode.OdeWorm;
import org.wormsim.physics.planar.PlanarWorm;

/** Hill's force–velocity law of the muscle cells (docs/MODEL.md §2), and its linearisation in the 3D engine. */
class ForceVelocityTest {
    private static final double V_MAX = 4;
    private static final double A = 0.25;

    private static WormConfig hill(String... more) {
        List<String> sets = new java.util.ArrayList<>(List.of("muscles.forceVelocity.law=HILL",
                "muscles.forceVelocity.maxShorteningRadPerS=" + V_MAX, "muscles.forceVelocity.curvature=" + A));
        sets.addAll(List.of(more));
        return ModelConfigs.loader().load(null, null, sets);
    }

    @Test
    void theFactorIsHillsHyperbolaFromRestToMaximalShortening() {
        JointTorqueModel m = new JointTorqueModel(hill().muscles());
        assertEquals(1, m.forceVelocityFactor(0), 1e-15);
        assertEquals(0, m.forceVelocityFactor(V_MAX), 1e-15);
        assertEquals(0, m.forceVelocityFactor(2 * V_MAX), 0, "no push beyond v_max");
        assertEquals(1, m.forceVelocityFactor(-3), 0, "lengthening: the isometric force");
        for (double x = 0.05; x < 1; x += 0.1) {
            // Hill 1938: (F + a)(v + b) = (F0 + a) b, with a/F0 = b/v_max
            double g = m.forceVelocityFactor(x * V_MAX);
            assertEquals(A * (1 + A), (g + A) * (x + A), 1e-12, "x = " + x);
            double d = 1e-6;
            double numeric = (m.forceVelocityFactor(x * V_MAX + d) - m.forceVelocityFactor(x * V_MAX - d)) / (2 * d);
            assertEquals(numeric, m.forceVelocitySlope(x * V_MAX), 1e-6 * Math.abs(numeric), "slope at x = " + x);
        }
        JointTorqueModel none = new JointTorqueModel(ModelConfigs.defaults().muscles());
        assertEquals(1, none.forceVelocityFactor(3), 0, "law NONE");
        assertEquals(0, none.forceVelocitySlope(3), 0, "law NONE");
    }

    @Test
    void theLinearisedTorqueIsHillsTorqueAtTheCurrentRateWithItsSlope() {
        JointTorqueModel m = new JointTorqueModel(hill().muscles());
        double[] a = new double[24 * 4];
        a[5 * 4 + Muscle.MVL.ordinal()] = 0.9;
        a[5 * 4 + Muscle.MVR.ordinal()] = 0.3;
        a[5 * 4 + Muscle.MDL.ordinal()] = 0.2;
        MuscleActivations act = MuscleActivations.of(a);
        double dv = 0.2;
        double lr = -0.05;
        for (double[] w : new double[][] {{1.5, 0.4}, {-2, 0.1}, {0.3, -1}}) {
            JointTorqueModel.LinearisedMuscle lin = m.linearised(act, 5, dv, lr, w[0], w[1]);
            double f = m.cellForce(Math.hypot(dv, lr));
            Torque exact = hillTorque(m, act, f, w[0], w[1]);
            assertEquals(exact.dv(), lin.unit().dv() * f - lin.dampingDv() * w[0] + lin.cross().dv(), 1e-9 * f);
            assertEquals(exact.lr(), lin.unit().lr() * f - lin.dampingLr() * w[1] + lin.cross().lr(), 1e-9 * f);
            double d = 1e-6;
            double slope = (hillTorque(m, act, f, w[0] + d, w[1]).dv() - hillTorque(m, act, f, w[0] - d, w[1]).dv()) / (2 * d);
            assertEquals(-slope, lin.dampingDv(), 1e-6 * f, "D/V damping is −∂M/∂ω at ω = " + w[0]);
            assertTrue(lin.dampingDv() >= 0 && lin.dampingLr() >= 0);
        }
    }

    /** M = Σ a_m F g(n̂_m·ω) n̂_m, summed directly. */
    private static Torque hillTorque(JointTorqueModel m, MuscleActivations act, double f, double wdv, double wlr) {
        double tdv = 0;
        double tlr = 0;
        for (Muscle c : Muscle.values()) {
            Torque n = m.direction(c);
            double g = m.forceVelocityFactor(n.dv() * wdv + n.lr() * wlr);
            tdv += act.get(5, c) * f * g * n.dv();
            tlr += act.get(5, c) * f * g * n.lr();
        }
        return new Torque(tdv, tlr);
    }

    @Test
    void aShorteningMusclePullsLessSoTheCrawlBendsLessAndBothEnginesAgree() {
        WormConfig c = hill();
        ClipFeatures planar = EngineGait.of(c, PlanarWorm::new, EngineFidelityTest.SECONDS, EngineFidelityTest.WARMUP_S)
                .features();
        ClipFeatures ode = EngineGait.of(ModelConfigs.loader().load(null, org.wormsim.model.Engine.ODE_3D, null, List.of(
                "muscles.forceVelocity.law=HILL", "muscles.forceVelocity.maxShorteningRadPerS=" + V_MAX,
                "muscles.forceVelocity.curvature=" + A)), OdeWorm::new, EngineFidelityTest.SECONDS,
                EngineFidelityTest.WARMUP_S).features();
        ClipFeatures without = EngineGait.of(ModelConfigs.defaults(), PlanarWorm::new, EngineFidelityTest.SECONDS,
                EngineFidelityTest.WARMUP_S).features();
        System.out.printf(java.util.Locale.ROOT, "ForceVelocityTest amplitude: planar %.2f %%, ODE %.2f %%, without the law %.2f %%;"
                + " speed planar %.1f, ODE %.1f µm/s%n", planar.amplitudePercent(), ode.amplitudePercent(),
                without.amplitudePercent(), planar.meanForwardSpeedUmPerS(), ode.meanForwardSpeedUmPerS());
        assertTrue(planar.amplitudePercent() < 0.95 * without.amplitudePercent(), "the law lowers the force of shortening cells");
        assertEquals(ode.amplitudePercent(), planar.amplitudePercent(), 0.05 * ode.amplitudePercent(), "amplitude, engines");
        assertEquals(ode.meanForwardSpeedUmPerS(), planar.meanForwardSpeedUmPerS(), 0.03 * ode.meanForwardSpeedUmPerS(),
                "speed, engines");
    }
}
