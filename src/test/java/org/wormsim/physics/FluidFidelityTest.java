package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.physics.ode.OdeWorm;
import org.wormsim.physics.planar.PlanarWorm;

/**
 * Both engines swim the same way in water (docs/PHYSICS.md §6): in a fluid layer the drag acts on
 * every segment at its centre line and the layer keeps the body in the plane, so the 3D engine's
 * in-plane motion obeys the planar engine's equations and the predicted gap is zero, as on the
 * viscous film. The tolerances are the convergence criteria both engines meet (speed 3 %,
 * amplitude and every joint's mean |bend| 5 %), on {@value EngineFidelityTest#SECONDS} s runs under
 * the CPG at each engine's own step.
 */
class FluidFidelityTest {
    @Test
    void planarAnd3dSwimTheSameInWater() {
        List<String> water = List.of("environment.medium=FLUID", "environment.fluid.viscosityMPaS=1");
        EngineGait ode = EngineGait.of(ModelConfigs.loader().load(null, Engine.ODE_3D, null, water), OdeWorm::new,
                EngineFidelityTest.SECONDS, EngineFidelityTest.WARMUP_S);
        EngineGait planar = EngineGait.of(ModelConfigs.loader().load(null, Engine.PLANAR, null, water), PlanarWorm::new,
                EngineFidelityTest.SECONDS, EngineFidelityTest.WARMUP_S);
        GaitDeviation d = new GaitDeviation(ode, planar);
        System.out.println("FluidFidelityTest ODE    " + ode.summary());
        System.out.println("FluidFidelityTest planar " + planar.summary());
        System.out.println("FluidFidelityTest planar against ODE: " + d.line());
        assertTrue(ode.features().meanForwardSpeedUmPerS() > 5, "it swims forward: " + ode.summary());
        d.assertWithin("planar against 3D in water", 0.03, 0.05);
    }
}
