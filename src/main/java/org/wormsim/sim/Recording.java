package org.wormsim.sim;

import java.util.List;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * The frames a run recorded and, if it stopped early, why.
 *
 * @param frames the frames recorded, in order
 * @param failure the numerical failure that stopped the run, or null when it finished
 * @param physicsSteps physics steps taken
 * @param unconvergedSteps step solves that did not converge on their own and were redone as smaller
 *     steps ({@link org.wormsim.physics.WormPhysics#unconvergedSteps()})
 * @param firstUnconvergedTimeS end of the first step that had to be redone, s; NaN if none
 */
public record Recording(List<SkeletonFrame> frames, SimulationFailure failure, long physicsSteps,
        long unconvergedSteps, double firstUnconvergedTimeS) {
    /**
     * Share of the physics steps that may be redone in a run that counts as converged: a redone
     * step is an event (a contact set that changed twice in a step, a Newton solve that hit its
     * cap), not the rule; a run where more than one step in a hundred needs it is taking too large
     * a step for its model (docs/PHYSICS.md §9).
     */
    public static final double MAX_UNCONVERGED_FRACTION = 0.01;

    public Recording {
        frames = List.copyOf(frames);
    }

    public boolean complete() {
        return failure == null;
    }

    /** Whether more than {@link #MAX_UNCONVERGED_FRACTION} of the steps had to be redone. */
    public boolean tooManyUnconverged() {
        return physicsSteps > 0 && unconvergedSteps > MAX_UNCONVERGED_FRACTION * physicsSteps;
    }
}
