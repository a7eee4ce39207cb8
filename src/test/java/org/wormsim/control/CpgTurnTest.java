package org.wormsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.ConfigException;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodySide;
import org.wormsim.model.Cpg;
import org.wormsim.model.Direction;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Turn;

/** The CPG's own turns ({@code cpg.omegaTurns}, {@link Turn}): what they drive and what they leave alone. */
class CpgTurnTest {
    private final Cpg base = ModelConfigs.defaults().cpg();

    private Cpg withTurns(Direction start, List<Double> reversals, List<Double> turns, Turn turn) {
        return new Cpg(base.wavelengthJoints(), base.intervalMs(), base.weights(), start, reversals, turns, turn, base.behaviour());
    }

    @Test
    void aTurnReachesEachJointAsTheWaveDoesDrivesItFullyToItsSideAtItsPeakAndOutsideItChangesNothing() {
        Turn turn = new Turn(1, BodySide.VENTRAL, 4);
        double tick = base.intervalMs() / 1000;
        double lastJointEnds = 5 + 4 + 23 * tick;
        CpgController plain = new CpgController(withTurns(Direction.FORWARD, List.of(), List.of(), turn));
        CpgController turning = new CpgController(withTurns(Direction.FORWARD, List.of(), List.of(5.0), turn));
        for (int step = 0; step <= 400; step++) {
            double t = step * 0.05;
            MuscleActivations a = plain.update(t, null);
            MuscleActivations b = turning.update(t, null);
            if (t < 5 || t > lastJointEnds + 1e-9) {
                assertEquals(a, b, "outside the turn, t = " + t);
            }
            for (int k = 0; k < 24; k++) {
                double peak = 5 + 2 + k * tick;
                if (Math.abs(t - peak) < 1e-9) {
                    assertEquals(1, b.get(k, Muscle.MVL), 1e-12, "joint " + (k + 1) + " at its peak");
                    assertEquals(0, b.get(k, Muscle.MDL), 0, "joint " + (k + 1) + " at its peak");
                }
                if (t < 5 + k * tick - 1e-9) {
                    assertEquals(a.get(k, Muscle.MVL), b.get(k, Muscle.MVL), 0, "joint " + (k + 1) + " before the turn reaches it");
                }
            }
        }
    }

    @Test
    void aDorsalTurnDrivesTheDorsalCells() {
        CpgController c = new CpgController(withTurns(Direction.FORWARD, List.of(), List.of(2.0),
                new Turn(1, BodySide.DORSAL, 2)));
        double peakOfJoint11 = 2 + 1 + 10 * base.intervalMs() / 1000;
        MuscleActivations a = c.update(peakOfJoint11, null);
        assertEquals(1, a.get(10, Muscle.MDR), 1e-12);
        assertEquals(0, a.get(10, Muscle.MVR), 0);
    }

    @Test
    void aTurnEndsAReversalAndAfterItTheWaveRunsForward() {
        Cpg c = withTurns(Direction.FORWARD, List.of(2.0), List.of(5.0), Cpg.DEFAULT_TURN);
        assertEquals(Direction.BACKWARD, c.directionAt(4.9));
        assertEquals(Direction.FORWARD, c.directionAt(5.0));
        assertEquals(Direction.FORWARD, c.directionAt(30));
        Cpg later = withTurns(Direction.FORWARD, List.of(2.0, 12.0), List.of(5.0), Cpg.DEFAULT_TURN);
        assertEquals(Direction.BACKWARD, later.directionAt(12.5), "a reversal after the turn flips again");
        Cpg tie = withTurns(Direction.FORWARD, List.of(5.0), List.of(5.0), Cpg.DEFAULT_TURN);
        assertEquals(Direction.BACKWARD, tie.directionAt(5.0), "a reversal at a turn's start counts after it");
    }

    @Test
    void aTurnWhoseForwardWaveComesLaterBendsTheBodyWhileTheReversalRunsOn() {
        Turn late = new Turn(1, BodySide.VENTRAL, 4, 1.5);
        Cpg c = withTurns(Direction.FORWARD, List.of(2.0), List.of(5.0), late);
        assertEquals(Direction.BACKWARD, c.directionAt(5.0), "the turn has started, its forward wave not yet");
        assertEquals(Direction.BACKWARD, c.directionAt(6.49));
        assertEquals(Direction.FORWARD, c.directionAt(6.5));
        Cpg now = withTurns(Direction.FORWARD, List.of(2.0), List.of(5.0), Cpg.DEFAULT_TURN);
        for (double t = 4.9; t < 10; t += 0.1) {
            assertEquals(now.turnAt(t), c.turnAt(t), 0, "the bend keeps its own time, t = " + t);
        }
        Cpg tie = withTurns(Direction.FORWARD, List.of(6.5), List.of(5.0), late);
        assertEquals(Direction.BACKWARD, tie.directionAt(6.6), "a reversal at the forward wave's start counts after it");
        ConfigException e = assertThrows(ConfigException.class, () -> ModelConfigs.loader().load(null, null,
                List.of("cpg.turn.forwardAfterS=-1")));
        assertEquals("cpg.turn.forwardAfterS", e.field());
    }

    @Test
    void aTurnThatStartsBeforeTheLastOneEndsIsRefused() {
        ConfigException e = assertThrows(ConfigException.class, () -> ModelConfigs.loader().load(null, null,
                List.of("cpg.omegaTurns=[10, 12]", "cpg.turn.durationS=4")));
        assertEquals("cpg.omegaTurns[1]", e.field());
        assertTrue(e.getMessage().contains("turn.durationS"), e.getMessage());
    }
}
