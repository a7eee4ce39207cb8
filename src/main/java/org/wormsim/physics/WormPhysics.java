package org.wormsim.physics;

import org.wormsim.model.BodyState;
import org.wormsim.model.LyingPose;
import org.wormsim.model.MuscleActivations;

/**
 * One simulated worm world advanced in fixed steps. Internal units and engine objects stay inside;
 * everything that comes out is in µm, seconds and radians.
 */
public interface WormPhysics extends AutoCloseable {
    /**
     * Advances the world by one fixed step with the given activations held constant over it.
     *
     * @throws SimulationFailure when the state goes numerically wrong (NaN, joints pulled apart,
     *     body leaving the plane); the message says when and where
     */
    void step(MuscleActivations activations);

    /**
     * Advances one step with the muscles relaxed and each joint's D/V bend driven by the
     * {@link PostureServo} from its value now to {@code bendsRad[k]} at the step's end (L/R bends
     * toward 0): a measured posture replayed, the medium deciding where the body goes.
     *
     * @throws SimulationFailure as {@link #step}
     */
    void stepPosed(double[] bendsRad);

    /** Lays the body at rest in {@code pose}; only before the first step. */
    void place(LyingPose pose);

    /** Simulated time, s. */
    double timeS();

    /** The current state in user units. */
    BodyState snapshot();

    /**
     * Physics steps in which a solve did not converge on its own and was redone as smaller steps
     * (each engine's class comment says what converging means for it); at most the steps taken.
     * 0 for engines whose solver is exact.
     */
    default long unconvergedSteps() {
        return 0;
    }

    /** Solver sub-steps each {@link #step} takes (at least 1); its cost grows with them. */
    default int subStepsPerStep() {
        return 1;
    }

    /** Releases engine resources; the world cannot be stepped afterwards. */
    @Override
    void close();
}
