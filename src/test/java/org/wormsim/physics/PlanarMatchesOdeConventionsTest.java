package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodyState;
import org.wormsim.model.Engine;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.ode.OdeWorm;
import org.wormsim.physics.planar.PlanarTestWorms;
import org.wormsim.physics.planar.PlanarWorm;

/** The planar engine reports the same frames, signs and skeleton points as the 3D reference. */
class PlanarMatchesOdeConventionsTest {
    private static BodyState after(WormPhysics w, MuscleActivations a, int steps) {
        for (int i = 0; i < steps; i++) {
            w.step(a);
        }
        return w.snapshot();
    }

    @Test
    void straightStartAndVentralHeadBendAgreeWithOdeWorm() {
        WormConfig base = ModelConfigs.defaults();
        WormConfig planarCfg = base.withNumerics(new Numerics(Engine.PLANAR, 2.5, 10));
        WormConfig odeCfg = base.withNumerics(new Numerics(Engine.ODE_3D, 2.5, 10));
        MuscleActivations relaxed = MuscleActivations.relaxed(24);
        MuscleActivations ventralHead = PlanarTestWorms.side(24, 0, true, 1.0);
        try (PlanarWorm p = new PlanarWorm(planarCfg); OdeWorm o = new OdeWorm(odeCfg)) {
            BodyState p0 = p.snapshot();
            BodyState o0 = o.snapshot();
            for (int i = 0; i < 26; i++) {
                for (int c = 0; c < 3; c++) {
                    assertEquals(o0.point(i, c), p0.point(i, c), 1e-6, "point " + i + " axis " + c);
                }
            }
            for (int i = 0; i < 25; i++) {
                for (int c = 0; c < 7; c++) {
                    assertEquals(o0.pose(i, c), p0.pose(i, c), 1e-6, "pose " + i + " component " + c);
                }
            }
            after(p, relaxed, 4);
            after(o, relaxed, 4);
            BodyState p1 = after(p, ventralHead, 40);
            BodyState o1 = after(o, ventralHead, 40);
            assertTrue(p1.dvAngle(0) > 0.01 && o1.dvAngle(0) > 0.01,
                    "planar " + p1.dvAngle(0) + ", ODE " + o1.dvAngle(0));
            // the head tip swings to the same side (y) in both
            assertTrue(Math.signum(p1.point(0, 1)) == Math.signum(o1.point(0, 1)) && Math.abs(p1.point(0, 1)) > 0.1,
                    "planar head y " + p1.point(0, 1) + ", ODE head y " + o1.point(0, 1));
        }
    }
}
