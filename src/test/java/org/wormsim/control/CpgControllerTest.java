package org.wormsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Cpg;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;

class CpgControllerTest {
    private final Cpg cpg = ModelConfigs.defaults().cpg();

    @Test
    void allActivationsAreZeroBeforeTheFirstTick() {
        CpgController c = new CpgController(cpg);
        MuscleActivations a = c.update(0.0, null);
        for (int k = 0; k < 24; k++) {
            for (Muscle m : Muscle.values()) {
                assertEquals(0.0, a.get(k, m));
            }
        }
        assertEquals(0.0, c.update(0.149, null).get(0, Muscle.MVL));
    }

    @Test
    void headFollowsSineOfTickOverWavelength() {
        CpgController c = new CpgController(cpg);
        for (int n = 1; n <= 30; n++) {
            c.update(n * 0.150, null);
            assertEquals(Math.sin(2 * Math.PI * n / 22), c.interneuron(0), 1e-12, "tick " + n);
        }
    }

    @Test
    void periodIsWavelengthTimesInterval() {
        assertEquals(3.3, cpg.periodS(), 1e-12);
        CpgController c = new CpgController(cpg);
        c.update(5 * 0.150, null);
        double a5 = c.interneuron(0);
        c.update((5 + 22) * 0.150, null);
        assertEquals(a5, c.interneuron(0), 1e-12);
    }

    @Test
    void waveAdvancesExactlyOneJointPerTick() {
        CpgController c = new CpgController(cpg);
        c.update(10 * 0.150, null);
        double[] before = new double[24];
        for (int k = 0; k < 24; k++) {
            before[k] = c.interneuron(k);
        }
        c.update(11 * 0.150, null);
        for (int k = 0; k < 23; k++) {
            assertEquals(before[k], c.interneuron(k + 1), 0.0, "joint " + (k + 2));
        }
        assertEquals(0.0, c.interneuron(12), "joint 13 not yet reached after 11 ticks");
    }

    @Test
    void valuesHoldBetweenTicks() {
        CpgController c = new CpgController(cpg);
        c.update(0.30, null);
        double held = c.interneuron(0);
        c.update(0.449, null);
        assertEquals(held, c.interneuron(0));
        assertEquals(2, c.ticks());
    }

    @Test
    void positiveInterneuronDrivesVentralCellsWithTable3Weight() {
        CpgController c = new CpgController(cpg);
        MuscleActivations a = c.update(0.150, null);
        double a1 = Math.sin(2 * Math.PI / 22);
        assertEquals(a1 * 0.45, a.get(0, Muscle.MVL), 1e-12);
        assertEquals(a1 * 0.45, a.get(0, Muscle.MVR), 1e-12);
        assertEquals(0.0, a.get(0, Muscle.MDL));
        assertEquals(0.0, a.get(0, Muscle.MDR));
    }

    @Test
    void negativeInterneuronDrivesDorsalCellsOnly() {
        CpgController c = new CpgController(cpg);
        MuscleActivations a = c.update(14 * 0.150, null);
        double a1 = Math.sin(2 * Math.PI * 14 / 22);
        assertEquals(-a1 * 0.45, a.get(0, Muscle.MDL), 1e-12);
        assertEquals(-a1 * 0.45, a.get(0, Muscle.MDR), 1e-12);
        assertEquals(0.0, a.get(0, Muscle.MVL));
        assertEquals(0.0, a.get(0, Muscle.MVR));
    }

    @Test
    void weightsAreTable3() {
        List<Double> expected = List.of(0.45, 0.55, 0.90, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
                0.90, 0.80, 0.70, 0.60, 0.50, 0.40, 0.30, 0.30, 0.20, 0.10);
        assertEquals(expected, cpg.weights());
        CpgController c = new CpgController(cpg);
        MuscleActivations a = null;
        for (int n = 1; n <= 40; n++) {
            a = c.update(n * 0.150, null);
        }
        for (int k = 0; k < 24; k++) {
            double ak = c.interneuron(k);
            Muscle cell = ak > 0 ? Muscle.MVR : Muscle.MDR;
            assertEquals(Math.abs(ak) * expected.get(k), a.get(k, cell), 1e-12, "joint " + (k + 1));
        }
    }

    private Cpg cpg(org.wormsim.model.Direction d, List<Double> reversals) {
        return new Cpg(cpg.wavelengthJoints(), cpg.intervalMs(), cpg.weights(), d, reversals, List.of(), cpg.turn(), cpg.behaviour());
    }

    /** Backward, the tail joint takes the oscillator and the wave moves one joint toward the head per tick. */
    @Test
    void backwardTheWaveStartsAtTheTailAndRunsTowardTheHead() {
        CpgController c = new CpgController(cpg(org.wormsim.model.Direction.BACKWARD, List.of()));
        c.update(10 * 0.150, null);
        assertEquals(Math.sin(2 * Math.PI * 10 / 22), c.interneuron(23), 1e-12);
        double[] before = new double[24];
        for (int k = 0; k < 24; k++) {
            before[k] = c.interneuron(k);
        }
        c.update(11 * 0.150, null);
        for (int k = 1; k < 24; k++) {
            assertEquals(before[k], c.interneuron(k - 1), 0.0, "joint " + k);
        }
        assertEquals(0.0, c.interneuron(0), "the head is not reached after 11 ticks");
    }

    /** A reversal flips the direction from its time on: ticks after 1.5 s shift toward the head. */
    @Test
    void aReversalFlipsTheDirectionOfTheShiftFromItsTimeOn() {
        Cpg rev = cpg(org.wormsim.model.Direction.FORWARD, List.of(1.5));
        assertEquals(org.wormsim.model.Direction.FORWARD, rev.directionAt(1.49));
        assertEquals(org.wormsim.model.Direction.BACKWARD, rev.directionAt(1.5));
        CpgController c = new CpgController(rev);
        c.update(9 * 0.150, null);
        double[] before = new double[24];
        for (int k = 0; k < 24; k++) {
            before[k] = c.interneuron(k);
        }
        c.update(10 * 0.150, null);
        for (int k = 1; k < 24; k++) {
            assertEquals(before[k], c.interneuron(k - 1), 0.0, "joint " + k + " after the reversal");
        }
        assertEquals(Math.sin(2 * Math.PI * 10 / 22), c.interneuron(23), 1e-12);
    }

    @Test
    void reversalTimesMustIncrease() {
        org.junit.jupiter.api.Assertions.assertThrows(org.wormsim.base.ConfigException.class,
                () -> cpg(org.wormsim.model.Direction.FORWARD, List.of(5.0, 5.0)));
        org.junit.jupiter.api.Assertions.assertThrows(org.wormsim.base.ConfigException.class,
                () -> ModelConfigs.loader().load(null, List.of("cpg.reversals=[-1]")));
        assertEquals(org.wormsim.model.Direction.BACKWARD,
                ModelConfigs.loader().load(null, List.of("cpg.direction=backward")).cpg().direction());
    }
}
