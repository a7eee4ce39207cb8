package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineGait;
import org.wormsim.physics.GaitDeviation;
import org.wormsim.physics.planar.PlanarWorm;

/**
 * The 3D engine's Coulomb law ({@code --preset paper}, {@link AgarContacts}) is the planar engine's
 * (docs/PHYSICS.md §4.2): friction bounded by each box's weight, 2μN per merged pair of corners.
 * Its gait therefore does not depend on the contact compliance, which only sets how the normal
 * force is shared between a box's corners (a decade softer support: speed within 3 %, amplitude
 * and every joint's mean |bend| within 5 %, the convergence criteria of PHYSICS.md), and at the 3D
 * engine's 20 ms step it crawls as the planar worm does in speed (3 %) and amplitude (5 %); its
 * tail's small bends converge to the planar engine's only at finer steps (VALIDATION.md §6, where
 * the 5 ms step meets every criterion). The n2-agar worm, whose friction is far less anisotropic,
 * crawls as the planar one within every criterion at 20 ms. It fails for friction bounds taken
 * from the solved normal forces, as the law was until 2026-12-25 (ODE's {@code dContactApprox1} on
 * the four corners: a decade softer support then moved the speed by 4.1 % and J21's bend by 28 %,
 * the paper worm's speed and amplitude were 6.0 % and 16 % from the planar worm's, the n2-agar
 * worm's 19.6 % and 7.1 %).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class OdeCoulombTest {
    private static final double SECONDS = 15;
    private static final double WARMUP_S = 5;
    private static final double SPEED_TOLERANCE = 0.03;
    private static final double SHAPE_TOLERANCE = 0.05;

    private EngineGait ode;

    private static WormConfig paper(Engine engine) {
        return ModelConfigs.loader().load("paper", engine, null, List.of());
    }

    @BeforeAll
    void runTheDefault() {
        ode = EngineGait.of(paper(Engine.ODE_3D), OdeWorm::new, SECONDS, WARMUP_S);
        System.out.println("OdeCoulombTest ODE " + ode.summary());
    }

    @Test
    void aDecadeSofterSupportGivesTheSameGait() {
        OdeOptions d = OdeOptions.defaults();
        OdeOptions soft = d.withContactSoftness(d.contactErp(), 10 * d.contactCfm());
        EngineGait other = EngineGait.of(paper(Engine.ODE_3D), c -> new OdeWorm(c, soft), SECONDS, WARMUP_S);
        GaitDeviation dev = new GaitDeviation(ode, other);
        System.out.println("OdeCoulombTest contact CFM ×10: " + dev.line());
        dev.assertWithin("contact CFM ×10", SPEED_TOLERANCE, SHAPE_TOLERANCE);
    }

    /**
     * The n2-agar worm (Coulomb, μ_lat/μ_ax = 3.7 against the paper's 100) slips more, and its
     * bends converge at 20 ms: the 3D worm crawls as the planar one within every criterion.
     */
    @Test
    void theN2AgarWormCrawlsAsThePlanarOneInSpeedAmplitudeAndEveryJoint() {
        EngineGait ode3d = EngineGait.of(ModelConfigs.loader().load("n2-agar", Engine.ODE_3D, null, List.of()), OdeWorm::new,
                SECONDS, WARMUP_S);
        EngineGait planar = EngineGait.of(ModelConfigs.loader().load("n2-agar", Engine.PLANAR, null, List.of()),
                PlanarWorm::new, SECONDS, WARMUP_S);
        GaitDeviation dev = new GaitDeviation(ode3d, planar);
        System.out.println("OdeCoulombTest n2-agar, planar against ODE: " + dev.line());
        dev.assertWithin("n2-agar, planar against ODE", SPEED_TOLERANCE, SHAPE_TOLERANCE);
    }

    @Test
    void crawlsAsThePlanarWormDoesInSpeedAndAmplitude() {
        EngineGait planar = EngineGait.of(paper(Engine.PLANAR), PlanarWorm::new, SECONDS, WARMUP_S);
        GaitDeviation dev = new GaitDeviation(ode, planar);
        System.out.println("OdeCoulombTest planar against ODE: " + dev.line());
        assertTrue(ode.features().meanForwardSpeedUmPerS() > 50, "ODE crawls forward: " + ode.summary());
        assertTrue(Math.abs(dev.speed()) < SPEED_TOLERANCE, String.format(Locale.ROOT, "speed %+.2f %%", 100 * dev.speed()));
        assertTrue(Math.abs(dev.amplitude()) < SHAPE_TOLERANCE,
                String.format(Locale.ROOT, "amplitude %+.2f %%", 100 * dev.amplitude()));
    }
}
