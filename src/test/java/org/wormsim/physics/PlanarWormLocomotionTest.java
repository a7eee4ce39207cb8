package org.wormsim.physics;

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

class PlanarWormLocomotionTest {
    private static GaitMeasurement.Gait gait(WormConfig c, PlanarOptions o, double seconds) {
        return GaitMeasurement.run(c, cfg -> new PlanarWorm(cfg, o), seconds, 6.6, 0.05);
    }

    private static double meanBend(GaitMeasurement.Gait g) {
        double s = 0;
        for (double b : g.meanBend()) {
            s += b;
        }
        return s / g.meanBend().length;
    }

    @Test
    void cpgDrivesTheWormHeadFirstWithATravellingWaveAtTheCpgFrequency() {
        GaitMeasurement.Gait g = gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS), PlanarOptions.DEFAULT, 30);
        assertTrue(g.speedUmPerS() > 120 && g.speedUmPerS() < 200, g.summary());
        assertEquals(1 / 3.3, g.frequencyHz(), 0.01, g.summary());
        double[] b = g.meanBend();
        assertTrue(b[10] > b[0] && b[10] > b[22], "bend should peak mid-body: " + g.summary());
    }

    @Test
    void isotropicFrictionMakesLessThanATenthOfTheAnisotropicProgress() {
        double aniso = gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS), PlanarOptions.DEFAULT, 20).speedUmPerS();
        for (double mu : new double[] {0.1, 10}) {
            GaitMeasurement.Gait iso = gait(PlanarTestWorms.config(PlanarTestWorms.STEP_MS, mu, mu), PlanarOptions.DEFAULT, 20);
            assertTrue(Math.abs(iso.speedUmPerS()) < 0.1 * aniso, "mu = " + mu + ": " + iso.summary());
        }
    }

    /** SPEC §5: halving the physics step changes centroid speed and mean bend by less than 2%. */
    @Test
    void halvingTheStepChangesSpeedAndMeanBendByLessThanTwoPercent() {
        double h = PlanarTestWorms.STEP_MS;
        GaitMeasurement.Gait a = gait(PlanarTestWorms.config(h), PlanarOptions.DEFAULT, 30);
        GaitMeasurement.Gait b = gait(PlanarTestWorms.config(h / 2), PlanarOptions.DEFAULT, 30);
        assertEquals(b.speedUmPerS(), a.speedUmPerS(), 0.02 * b.speedUmPerS(), a.summary() + "\n" + b.summary());
        assertEquals(meanBend(b), meanBend(a), 0.02 * meanBend(b));
        assertEquals(b.amplitudePct(), a.amplitudePct(), 0.02 * b.amplitudePct());
        for (int k = 0; k < a.meanBend().length; k++) {
            assertEquals(b.meanBend()[k], a.meanBend()[k], 0.03 * b.meanBend()[k], "joint " + (k + 1));
        }
    }

    /** The Coulomb rounding ε is far below the motion: 100× narrower changes the gait by &lt; 0.1%. */
    @Test
    void frictionRoundingIsNegligible() {
        WormConfig c = PlanarTestWorms.config(PlanarTestWorms.STEP_MS);
        GaitMeasurement.Gait a = gait(c, PlanarOptions.DEFAULT, 15);
        GaitMeasurement.Gait b = gait(c, PlanarOptions.DEFAULT.withFrictionSmoothing(
                PlanarOptions.DEFAULT.frictionSmoothingUmPerS() / 100), 15);
        assertEquals(b.speedUmPerS(), a.speedUmPerS(), 1e-3 * b.speedUmPerS());
        assertEquals(b.amplitudePct(), a.amplitudePct(), 1e-3 * b.amplitudePct());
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
