package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.control.CpgController;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.EngineGait;

/**
 * Whole runs of the planar engine under the CPG, measured by the feature extractor ({@link EngineGait}):
 * head-first crawling with a travelling wave, isotropic friction, step convergence (docs/MODEL.md §5),
 * friction rounding, determinism and long-run integrity (docs/PHYSICS.md §8.3–8.4).
 */
class PlanarWormLocomotionTest {
    /** Runs the CPG for {@code seconds} and measures the frames after the first two CPG periods (6.6 s). */
    private static EngineGait gait(WormConfig c, PlanarOptions o, double seconds) {
        return EngineGait.of(c, cfg -> new PlanarWorm(cfg, o), seconds, 6.6);
    }

    private static double meanBend(EngineGait g) {
        double s = 0;
        for (double b : g.meanAbsBendRad()) {
            s += b;
        }
        return s / g.meanAbsBendRad().length;
    }

    private static double speed(EngineGait g) {
        return g.features().meanForwardSpeedUmPerS();
    }

    private static double amplitude(EngineGait g) {
        return g.features().amplitudePercent();
    }

    @Test
    void cpgDrivesTheWormHeadFirstWithATravellingWaveAtTheCpgFrequency() {
        EngineGait g = gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS), PlanarOptions.DEFAULT, 30);
        assertTrue(speed(g) > 120 && speed(g) < 200, g.summary());
        assertEquals(1 / 3.3, g.features().frequencyHz(), 0.01, g.summary());
        assertEquals(1, g.features().waveDirection(), "the wave runs head to tail: " + g.summary());
        double[] b = g.meanAbsBendRad();
        assertTrue(b[10] > b[0] && b[10] > b[22], "bend should peak mid-body: " + g.summary());
    }

    @Test
    void isotropicFrictionMakesLessThanATenthOfTheAnisotropicProgress() {
        double aniso = speed(gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS), PlanarOptions.DEFAULT, 20));
        for (double mu : new double[] {0.1, 10}) {
            EngineGait iso = gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS, mu, mu), PlanarOptions.DEFAULT, 20);
            assertTrue(Math.abs(speed(iso)) < 0.1 * aniso, "mu = " + mu + ": " + iso.summary());
        }
    }

    /** docs/MODEL.md §5: halving the physics step changes centroid speed and mean bend by less than 2%. */
    @Test
    void halvingTheStepChangesSpeedAndMeanBendByLessThanTwoPercent() {
        double h = PlanarTestWorms.STEP_MS;
        EngineGait a = gait(PlanarTestWorms.config(h), PlanarOptions.DEFAULT, 30);
        EngineGait b = gait(PlanarTestWorms.config(h / 2), PlanarOptions.DEFAULT, 30);
        assertEquals(speed(b), speed(a), 0.02 * speed(b), a.summary() + "\n" + b.summary());
        assertEquals(meanBend(b), meanBend(a), 0.02 * meanBend(b));
        assertEquals(amplitude(b), amplitude(a), 0.02 * amplitude(b));
        for (int k = 0; k < a.meanAbsBendRad().length; k++) {
            assertEquals(b.meanAbsBendRad()[k], a.meanAbsBendRad()[k], 0.03 * b.meanAbsBendRad()[k], "joint " + (k + 1));
        }
    }

    /** The Coulomb rounding ε is far below the motion: 100× narrower changes the gait by &lt; 0.1%. */
    @Test
    void frictionRoundingIsNegligible() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        EngineGait a = gait(c, PlanarOptions.DEFAULT, 15);
        EngineGait b = gait(c, PlanarOptions.DEFAULT.withFrictionSmoothing(
                PlanarOptions.DEFAULT.frictionSmoothingUmPerS() / 100), 15);
        assertEquals(speed(b), speed(a), 1e-3 * speed(b));
        assertEquals(amplitude(b), amplitude(a), 1e-3 * amplitude(b));
        assertEquals(meanBend(b), meanBend(a), 1e-3 * meanBend(b));
    }

    @Test
    void runsAreBitIdentical() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        List<double[]> first = trace(c, 8);
        List<double[]> second = trace(c, 8);
        assertEquals(first.size(), second.size());
        for (int i = 0; i < first.size(); i++) {
            assertArrayEquals(first.get(i), second.get(i));
        }
    }

    /** 2 simulated minutes under the CPG: every value finite and every segment keeps its length. */
    @Test
    void longRunStaysFiniteAndKeepsTheBodyIntact() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        List<double[]> frames = trace(c, 120);
        double[] last = frames.get(frames.size() - 1);
        for (double v : last) {
            assertTrue(Double.isFinite(v));
        }
        for (int i = 0; i < 25; i++) {
            double d = Math.hypot(last[2 * i + 2] - last[2 * i], last[2 * i + 3] - last[2 * i + 1]);
            assertEquals(c.body().segment(i).lengthUm(), d, 1e-6, "segment S" + (i + 1));
        }
    }

    /** Planar points and D/V angles every 0.5 s. */
    private static List<double[]> trace(WormConfig c, double seconds) {
        List<double[]> out = new ArrayList<>();
        CpgController cpg = new CpgController(c.cpg());
        int spc = c.numerics().stepsPerControl();
        long total = Math.round(seconds / c.numerics().stepS());
        long every = Math.round(0.5 / c.numerics().stepS());
        try (PlanarWorm w = new PlanarWorm(c)) {
            MuscleActivations a = null;
            for (long s = 0; s < total; s++) {
                if (s % spc == 0) {
                    a = cpg.update(w.timeS(), null);
                }
                w.step(a);
                if ((s + 1) % every == 0) {
                    BodyState st = w.snapshot();
                    double[] xy = st.planarPointsUm();
                    double[] row = new double[xy.length + 2 * st.jointCount()];
                    System.arraycopy(xy, 0, row, 0, xy.length);
                    for (int k = 0; k < st.jointCount(); k++) {
                        row[xy.length + 2 * k] = st.dvAngle(k);
                        row[xy.length + 2 * k + 1] = st.dvRate(k);
                    }
                    out.add(row);
                }
            }
        }
        return out;
    }
}
