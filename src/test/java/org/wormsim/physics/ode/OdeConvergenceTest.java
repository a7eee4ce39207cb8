package org.wormsim.physics.ode;

import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineFidelityTest;
import org.wormsim.physics.EngineGait;
import org.wormsim.physics.GaitDeviation;

/**
 * The default 3D worm is converged in its numerical settings (docs/PHYSICS.md §5): against a quarter
 * of its step (20 ms → 2.5 ms, an eighth) and against a support compliance (contact CFM) a decade softer and a
 * decade stiffer than the default, its forward speed agrees within 3 %, its amplitude and every
 * joint's mean |bend| within 5 %, on {@value EngineFidelityTest#SECONDS} s runs under the CPG. These are
 * the convergence criteria PHYSICS.md quotes for both engines. It fails for a step-dependent drive or
 * drag (a stop's ERP or CFM not scaled with h, a damper whose force depends on the step) and for a
 * support whose compliance leaks into the gait (points sinking, lateral loads changing with CFM).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class OdeConvergenceTest {
    private static final double SPEED_TOLERANCE = 0.03;
    private static final double SHAPE_TOLERANCE = 0.05;

    private EngineGait base;

    @BeforeAll
    void runDefault() {
        base = run(OdeReference.config(), OdeOptions.defaults());
        System.out.println("OdeConvergenceTest default " + base.summary());
    }

    private static EngineGait run(WormConfig c, OdeOptions o) {
        return EngineGait.of(c, x -> new OdeWorm(x, o), EngineFidelityTest.SECONDS, EngineFidelityTest.WARMUP_S);
    }

    private void assertConverged(EngineGait other, String what) {
        GaitDeviation d = new GaitDeviation(base, other);
        System.out.println("OdeConvergenceTest " + what + ": " + d.line());
        d.assertWithin(what, SPEED_TOLERANCE, SHAPE_TOLERANCE);
    }

    @ParameterizedTest(name = "step {0} ms")
    @ValueSource(doubles = {2.5})
    void aQuarterStepGivesTheSameGait(double stepMs) {
        WormConfig c = ModelConfigs.loader().load(null, Engine.ODE_3D, null,
                List.of("numerics.stepMs=" + stepMs, "numerics.controlIntervalMs=10"));
        assertConverged(run(c, OdeOptions.defaults()), "step " + stepMs + " ms");
    }

    @ParameterizedTest(name = "contact CFM ×{0}")
    @ValueSource(doubles = {10, 0.1})
    void aDecadeSofterOrStifferSupportGivesTheSameGait(double factor) {
        OdeOptions d = OdeOptions.defaults();
        OdeOptions o = d.withContactSoftness(d.contactErp(), factor * d.contactCfm());
        assertConverged(run(OdeReference.config(), o), "contact CFM ×" + factor);
    }
}
