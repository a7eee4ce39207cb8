package org.wormsim.sim;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.model.BodyState;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.Spine;

/**
 * Runs a simulation for a duration and records, at a fixed frame rate, the skeleton the analyzer
 * would see: head tip, the joints and tail tip projected on the agar (SPEC §8). Frame i is taken
 * at the physics step nearest to i / fps; its time stamp is that step's exact time.
 */
public final class SkeletonRecorder {
    private final double seconds;
    private final double fps;

    /**
     * @param seconds duration, s &gt; 0
     * @param fps frames per simulated second, &gt; 0
     */
    public SkeletonRecorder(double seconds, double fps) {
        if (!(seconds > 0) || !(fps > 0)) {
            throw new IllegalArgumentException("seconds and fps must be > 0");
        }
        this.seconds = seconds;
        this.fps = fps;
    }

    /** Number of frames a full run records: frames at 0, 1/fps, … up to {@code seconds}. */
    public int frameCount() {
        return (int) Math.floor(seconds * fps + 1e-9) + 1;
    }

    public Recording run(Simulation sim, ProgressListener progress) {
        int n = frameCount();
        List<SkeletonFrame> frames = new ArrayList<>(n);
        try {
            for (int i = 0; i < n; i++) {
                sim.advanceTo(i / fps);
                frames.add(frame(i, sim.state()));
                progress.progress((i + 1) / (double) n);
            }
            return new Recording(frames, null);
        } catch (SimulationFailure f) {
            return new Recording(frames, f);
        }
    }

    static SkeletonFrame frame(int index, BodyState s) {
        return SkeletonFrame.ok(index, s.timeS(), Spine.of(s.planarPointsUm()));
    }
}
