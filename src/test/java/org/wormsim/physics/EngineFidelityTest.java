package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.ode.OdeReference;
import org.wormsim.physics.ode.OdeWorm;
import org.wormsim.physics.planar.PlanarWorm;

/**
 * The planar engine against the 3D engine on the default worm (viscous film) under the CPG
 * (docs/PHYSICS.md §6).
 * <p>
 * The physical argument: the film's drag depends on a segment's velocity and length, not on its
 * load, and its adhesion keeps every support point on the agar (the muscles' and the drag's pull on
 * a point is orders of magnitude below it). The 3D engine then carries the roll moment of the
 * bottom-face drag in its support rows without any point lifting, and its in-plane motion obeys the
 * same equations as the planar engine's (the boxes' roll and pitch inertia, ~10⁻²⁰ kg·m², only adds
 * transients of nanoseconds). The predicted gap is therefore zero, and what remains is each engine's
 * discretisation: the tolerances are the step-convergence criteria both engines meet (speed 3 %,
 * amplitude and every joint's mean |bend| 5 %), and the test also checks the premise (all support
 * points in contact at every step).
 * <p>
 * Both engines run {@value #SECONDS} s at their own numerics (planar 2.5 ms, ODE 10 ms) and are
 * measured after {@value #WARMUP_S} s by the feature extractor ({@link EngineGait}). It fails for a
 * sign error in either engine's joints or drag (the crawl reverses or stalls), a drag applied to the
 * wrong points or with the wrong weights (speed, bends), a support that lets points go, or a broken
 * CPG wiring (frequency).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
public class EngineFidelityTest {
    public static final double SECONDS = 20;
    public static final double WARMUP_S = 5;
    private static final double SPEED_TOLERANCE = 0.03;
    private static final double SHAPE_TOLERANCE = 0.05;
    /** The CPG's body-wave frequency 1/(λ Δt_cpg), Hz. */
    private static final double CPG_HZ = 1 / (22 * 0.15);

    private ClipFeatures ode;
    private ClipFeatures planar;
    private GaitDeviation deviation;
    private int fewestContacts = Integer.MAX_VALUE;

    @BeforeAll
    void runBothEngines() {
        EngineGait o = EngineGait.of(OdeReference.config(), c -> new WatchedEngine<>(new OdeWorm(c),
                w -> fewestContacts = Math.min(fewestContacts, w.contactPoints()), s -> { }), SECONDS, WARMUP_S);
        WormConfig p = ModelConfigs.defaults();
        EngineGait g = EngineGait.of(p, PlanarWorm::new, SECONDS, WARMUP_S);
        deviation = new GaitDeviation(o, g);
        System.out.println("EngineFidelityTest ODE    " + o.summary());
        System.out.println("EngineFidelityTest planar " + g.summary());
        System.out.println("EngineFidelityTest planar against ODE: " + deviation.line());
        ode = o.features();
        planar = g.features();
    }

    @Test
    void everySupportPointStaysOnTheAgar() {
        assertEquals(50, fewestContacts, "support points in contact, fewest at any step");
    }

    @Test
    void bothCrawlHeadFirstAtTheCpgFrequency() {
        assertTrue(ode.meanForwardSpeedUmPerS() > 50, "ODE forward speed " + ode.meanForwardSpeedUmPerS());
        assertEquals(1, ode.waveDirection(), "ODE body wave runs head to tail");
        assertEquals(1, planar.waveDirection(), "planar body wave runs head to tail");
        assertEquals(CPG_HZ, ode.frequencyHz(), 0.02 * CPG_HZ, "ODE body-wave frequency");
        assertEquals(CPG_HZ, planar.frequencyHz(), 0.02 * CPG_HZ, "planar body-wave frequency");
    }

    @Test
    void speedsAgreeWithinTheConvergenceTolerance() {
        double rel = deviation.speed();
        assertTrue(Math.abs(rel) < SPEED_TOLERANCE, String.format(Locale.ROOT, "planar %.2f vs ODE %.2f µm/s (%+.2f %%)",
                planar.meanForwardSpeedUmPerS(), ode.meanForwardSpeedUmPerS(), 100 * rel));
    }

    @Test
    void amplitudeAndEveryJointsBendAgreeWithinTheConvergenceTolerance() {
        assertEquals(ode.amplitudePercent(), planar.amplitudePercent(), SHAPE_TOLERANCE * ode.amplitudePercent(),
                "amplitude, %");
        for (int j = 1; j <= ode.jointCount(); j++) {
            assertEquals(ode.meanAbsBendRad(j), planar.meanAbsBendRad(j), SHAPE_TOLERANCE * ode.meanAbsBendRad(j),
                    "mean |bend| at J" + j);
        }
    }
}
