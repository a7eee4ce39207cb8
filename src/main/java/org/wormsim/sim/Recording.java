package org.wormsim.sim;

import java.util.List;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * The frames a run recorded and, if it stopped early, why.
 *
 * @param frames the frames recorded, in order
 * @param failure the numerical failure that stopped the run, or null when it finished
 */
public record Recording(List<SkeletonFrame> frames, SimulationFailure failure) {
    public Recording {
        frames = List.copyOf(frames);
    }

    public boolean complete() {
        return failure == null;
    }
}
