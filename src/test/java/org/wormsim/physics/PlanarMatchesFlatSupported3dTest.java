package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * Validation of the fast planar engine against the full 3D engine under the one assumption in
 * which they differ (docs/PHYSICS.md "Fidelity: planar vs 3D"): the planar engine lets each box's
 * friction act without a roll moment, as a segment lying flat on the agar. The 3D reference with its
 * agar contacts raised to the box centre height ({@link OdeOptions#frictionHeight()} = 1, which
 * removes exactly that moment and changes no vertical force) must then give the same gait: measured
 * over 10 s runs, speed +0.2 %, amplitude +3 %, mean |bend| J1–J20 within 10.5 %. Tolerances here
 * add the 3D engine's run-to-run spread (±3 % speed and amplitude, §5.1) and the shorter window.
 */
class PlanarMatchesFlatSupported3dTest {
    @Test
    void planarEngineReproducesThe3dGaitWhenFrictionExertsNoRollMoment() {
        GaitMeasurement.Gait ode = GaitMeasurement.run(OdeReference.config(),
                c -> new OdeWorm(c, OdeOptions.defaults().withFrictionHeight(1.0)), EngineFidelityTest.SECONDS,
                EngineFidelityTest.WARMUP_S, 0.05);
        GaitMeasurement.Gait planar = GaitMeasurement.run(PlanarTestWorms.config(PlanarTestWorms.STEP_MS),
                PlanarWorm::new, EngineFidelityTest.SECONDS, EngineFidelityTest.WARMUP_S, 0.05);
        String both = "ODE " + ode.summary() + "\nplanar " + planar.summary();
        assertEquals(ode.speedUmPerS(), planar.speedUmPerS(), 0.05 * ode.speedUmPerS(), both);
        assertEquals(ode.amplitudePct(), planar.amplitudePct(), 0.10 * ode.amplitudePct(), both);
        double[] o = ode.meanBend();
        double[] p = planar.meanBend();
        for (int k = 0; k < 20; k++) {
            assertEquals(o[k], p[k], 0.15 * o[k], String.format(Locale.ROOT, "J%d: %s", k + 1, both));
        }
        assertTrue(EngineFidelityTest.correlation(o, p) > 0.98, both);
    }
}
