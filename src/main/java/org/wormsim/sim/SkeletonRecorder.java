package org.wormsim.sim;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.Bounds;
import org.wormsim.base.InputException;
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
    /** Most solver steps (physics steps × sub-steps) one run may take: a day at the default 2.5 ms step. */
    public static final long MAX_SOLVER_STEPS = 40_000_000L;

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
        if (!(seconds * fps < Integer.MAX_VALUE - 1)) {
            throw new InputException("a run of " + Bounds.show(seconds) + " s at " + Bounds.show(fps)
                    + " frames/s would record more frames than a run can hold (2^31)");
        }
        this.seconds = seconds;
        this.fps = fps;
    }

    /** Number of frames a full run records: frames at 0, 1/fps, … up to {@code seconds}. */
    public int frameCount() {
        return FrameSampler.frameCount(seconds, fps);
    }

    /**
     * Runs {@code sim} to the end, recording every frame.
     *
     * @throws InputException before the first step when the run would take more than
     *     {@link #MAX_SOLVER_STEPS} solver steps
     */
    public Recording run(Simulation sim, ProgressListener progress) {
        if (fps > 1 / sim.stepS() * (1 + 1e-9)) {
            throw new InputException("--fps " + Bounds.show(fps) + ": at most one frame per physics step ("
                    + Bounds.show(1 / sim.stepS()) + " frames/s at the " + Bounds.show(1e3 * sim.stepS()) + " ms step)");
        }
        long steps = (long) Math.ceil(seconds / sim.stepS());
        long work = steps * sim.subStepsPerStep();
        if (work > MAX_SOLVER_STEPS) {
            throw new InputException(String.format(java.util.Locale.ROOT, "a run of %.6g s would take %d physics steps"
                    + " × %d solver sub-steps = %.3g solver steps, more than the %.0e one run may take (a day at"
                    + " the default step; see docs/MODEL.md §8): shorten the run%s", seconds, steps,
                    sim.subStepsPerStep(), (double) work, (double) MAX_SOLVER_STEPS,
                    sim.subStepsPerStep() > 1 ? ", or soften muscles.fMaxNm against the cuticle and damping" : ""));
        }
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
