package org.wormsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodyState;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Proprioception;

class ProprioceptiveControllerTest {
    private static final int JOINTS = 6;
    private static final List<Double> WEIGHTS = List.of(0.5, 0.6, 0.7, 0.8, 0.9, 1.0);
    /** Head drives joints 1–2 and senses 1–3 (threshold 1 rad); body units sense 2 joints (0.1 rad). */
    private static Proprioception params(double muscleMs) {
        return new Proprioception(2, 3, 1.0, 2, 0.1, muscleMs, 0);
    }

    /** A body lying in the plane with these D/V bends and no L/R bend. */
    private static BodyState bent(double timeS, double... dv) {
        double[] angles = new double[2 * dv.length];
        for (int k = 0; k < dv.length; k++) {
            angles[2 * k] = dv[k];
        }
        int n = dv.length + 1;
        return new BodyState(timeS, new double[3 * (n + 1)], new double[7 * n], angles, new double[angles.length]);
    }

    private static double ventral(MuscleActivations a, int k) {
        assertEquals(a.get(k, Muscle.MVL), a.get(k, Muscle.MVR), "left and right co-activated");
        return a.get(k, Muscle.MVL);
    }

    private static double dorsal(MuscleActivations a, int k) {
        assertEquals(a.get(k, Muscle.MDL), a.get(k, Muscle.MDR), "left and right co-activated");
        return a.get(k, Muscle.MDL);
    }

    /** With a muscle lag far shorter than the update interval each activation is its neuron's output × w_k. */
    private static ProprioceptiveController instant() {
        return new ProprioceptiveController(params(1e-3), WEIGHTS);
    }

    @Test
    void headStartsVentralThroughAFirstOrderMuscleLagAndTheBodyStartsRelaxed() {
        double tauS = 0.05;
        ProprioceptiveController c = new ProprioceptiveController(params(tauS * 1000), WEIGHTS);
        double[] straight = new double[JOINTS];
        assertEquals(0.0, ventral(c.update(0, bent(0, straight)), 0), "relaxed at t = 0");
        for (int n = 1; n <= 5; n++) {
            double t = 0.01 * n;
            MuscleActivations a = c.update(t, bent(t, straight));
            for (int k = 0; k < 2; k++) {
                assertEquals(WEIGHTS.get(k) * (1 - Math.exp(-t / tauS)), ventral(a, k), 1e-12, "head joint " + k);
                assertEquals(0.0, dorsal(a, k));
            }
            for (int k = 2; k < JOINTS; k++) {
                assertEquals(0.0, ventral(a, k) + dorsal(a, k), "body unit " + k + " has no input yet");
            }
        }
    }

    @Test
    void headSwitchesSideOnlyPastItsThresholdAndKeepsItInsideTheHysteresisBand() {
        ProprioceptiveController c = instant();
        double[][] steps = {
            {0.3, 0.3, 0.3, 0, 0, 0}, // Θ = 0.9 < θ_h: still ventral
            {0.35, 0.35, 0.35, 0, 0, 0}, // Θ = 1.05 > θ_h: dorsal
            {0, 0, 0, 0, 0, 0}, // inside the band: stays dorsal
            {-0.3, -0.3, -0.3, 0, 0, 0}, // Θ = -0.9: stays dorsal
            {-0.35, -0.35, -0.35, 0, 0, 0}, // Θ < -θ_h: ventral again
        };
        boolean[] ventralExpected = {true, false, false, false, true};
        for (int i = 0; i < steps.length; i++) {
            double t = 0.01 * (i + 1);
            MuscleActivations a = c.update(t, bent(t, steps[i]));
            for (int k = 0; k < 2; k++) {
                double w = WEIGHTS.get(k);
                assertEquals(ventralExpected[i] ? w : 0, ventral(a, k), 1e-12, "step " + i + " joint " + k);
                assertEquals(ventralExpected[i] ? 0 : w, dorsal(a, k), 1e-12, "step " + i + " joint " + k);
            }
        }
    }

    /**
     * A head held at half its threshold (Θ = θ_h / 2) switches once θ_h e^{−t/τ_a} falls below Θ, at
     * t = τ_a ln 2 (within the 10 ms update interval); with a fixed threshold it never does.
     */
    @Test
    void adaptingHeadThresholdSwitchesAHeldBendAfterTauTimesLnOfTheRatio() {
        double tauMs = 400;
        ProprioceptiveController adapting = new ProprioceptiveController(
                new Proprioception(2, 3, 1.0, 2, 0.1, 1e-3, tauMs), WEIGHTS);
        ProprioceptiveController fixed = instant();
        double[] held = {1.0 / 6, 1.0 / 6, 1.0 / 6, 0, 0, 0};
        double switchedS = Double.NaN;
        for (int i = 1; i <= 200; i++) {
            double t = 0.01 * i;
            if (Double.isNaN(switchedS) && dorsal(adapting.update(t, bent(t, held)), 0) > 0) {
                switchedS = t;
            }
            assertEquals(0.0, dorsal(fixed.update(t, bent(t, held)), 0), "fixed threshold at " + t + " s");
        }
        assertEquals(tauMs / 1000 * Math.log(2), switchedS, 0.01);
    }

    @Test
    void bodyUnitTakesTheSideOfTheAnteriorBendPastItsThresholdAndOnlyThen() {
        ProprioceptiveController c = instant();
        // unit 3 senses the mean bend of joints 1 and 2 (0-based); the head sum stays below θ_h
        double[][] steps = {
            {0, 0.05, 0.05, 0, 0, 0}, // mean 0.05 < θ_b: still relaxed
            {0, 0.15, 0.15, 0, 0, 0}, // mean 0.15 > θ_b: ventral
            {0, 0.05, 0.05, 0, 0, 0}, // inside the band: stays ventral
            {0, -0.15, -0.15, 0, 0, 0}, // past -θ_b: dorsal
        };
        double w = WEIGHTS.get(3);
        double[][] expected = {{0, 0}, {w, 0}, {w, 0}, {0, w}};
        for (int i = 0; i < steps.length; i++) {
            double t = 0.01 * (i + 1);
            MuscleActivations a = c.update(t, bent(t, steps[i]));
            assertEquals(expected[i][0], ventral(a, 3), 1e-12, "step " + i);
            assertEquals(expected[i][1], dorsal(a, 3), 1e-12, "step " + i);
        }
    }

    @Test
    void neverDrivesBothSidesOfAJointAtOnce() {
        ProprioceptiveController c = instant();
        for (int i = 1; i <= 200; i++) {
            double t = 0.01 * i;
            double[] dv = new double[JOINTS];
            for (int k = 0; k < JOINTS; k++) {
                dv[k] = 0.5 * Math.sin(2 * Math.PI * (t - 0.1 * k));
            }
            MuscleActivations a = c.update(t, bent(t, dv));
            for (int k = 0; k < JOINTS; k++) {
                assertEquals(0.0, ventral(a, k) * dorsal(a, k), "joint " + k + " at " + t + " s");
            }
        }
    }

    @Test
    void configuredKindPicksTheController() {
        var cpg = ModelConfigs.loader().load(null, List.of("controller.kind=cpg"));
        var prop = ModelConfigs.loader().load(null, List.of("controller.kind=proprioceptive"));
        assertInstanceOf(CpgController.class, Controller.of(cpg, 0));
        assertInstanceOf(ProprioceptiveController.class, Controller.of(prop, 0));
    }
}
