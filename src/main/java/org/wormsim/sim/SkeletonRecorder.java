package org.wormsim.sim;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.model.BodyState;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.Spine;

/**
 * Runs a simulation for a duration and records, at a fixed frame rate, the skeleton the analyzer
 * would see: head tip, the joints and tail tip projected on the agar (docs/FORMATS.md). Frames are taken
 * by {@link FrameSampler} (frame i at the physics step nearest to i / fps, stamped with that step's
 * exact time), as in the headless and offscreen scenes.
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
        return FrameSampler.frameCount(seconds, fps);
    }

    public Recording run(Simulation sim, ProgressListener progress) {
        int n = frameCount();
        List<SkeletonFrame> frames = new ArrayList<>(n);
        FrameSampler sampler = new FrameSampler(sim, fps, n, (i, state) -> {
            frames.add(frame(i, state));
            progress.progress((i + 1) / (double) n);
        });
        try {
            sampler.runToEnd();
            return new Recording(frames, null, sim.steps(), sim.unconvergedSteps(), sim.firstUnconvergedTimeS());
        } catch (SimulationFailure f) {
            return new Recording(frames, f, sim.steps(), sim.unconvergedSteps(), sim.firstUnconvergedTimeS());
        }
    }

    static SkeletonFrame frame(int index, BodyState s) {
        return SkeletonFrame.ok(index, s.timeS(), Spine.of(s.planarPointsUm()));
    }
}
