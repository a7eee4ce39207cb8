package org.wormsim.sim;

import org.wormsim.model.BodyState;

/**
 * Samples a simulation at a fixed frame rate: frame k is the state after
 * {@code Simulation.advanceTo(k / fps)}. Headless runs, offscreen clips and plain loops without jME
 * all sample through this class, so they record the same states; how the work is split across
 * render-loop iterations (wall-clock budgets) never changes which physics steps are taken.
 */
public final class FrameSampler {
    /** Receives each sampled frame, in order. */
    @FunctionalInterface
    public interface Listener {
        void frame(int index, BodyState state);
    }

    private final Simulation sim;
    private final double fps;
    private final int frames;
    private final Listener listener;
    private int next;

    /**
     * @param fps frames per simulated second, &gt; 0
     * @param frames number of frames to record (frame 0 at t = 0), ≥ 0
     */
    public FrameSampler(Simulation sim, double fps, int frames, Listener listener) {
        if (!(fps > 0) || frames < 0) {
            throw new IllegalArgumentException("need fps > 0 and frames >= 0, got " + fps + ", " + frames);
        }
        this.sim = sim;
        this.fps = fps;
        this.frames = frames;
        this.listener = listener;
    }

    /** Frames needed to cover {@code seconds} at {@code fps}, including the one at t = 0. */
    public static int frameCount(double seconds, double fps) {
        return (int) Math.floor(seconds * fps + 1e-9) + 1;
    }

    public boolean done() {
        return next >= frames;
    }

    /** Frames recorded so far. */
    public int recorded() {
        return next;
    }

    /**
     * Records frames until all are done or {@code budgetNanos} of wall time has passed (at least one
     * frame is recorded per call unless done).
     *
     * @return frames recorded by this call
     */
    public int advance(long budgetNanos) {
        long start = System.nanoTime();
        int n = 0;
        while (!done()) {
            sim.advanceTo(next / fps);
            listener.frame(next, sim.state());
            next++;
            n++;
            if (System.nanoTime() - start >= budgetNanos) {
                break;
            }
        }
        return n;
    }

    /** Records every remaining frame in a plain loop, without jME. */
    public void runToEnd() {
        advance(Long.MAX_VALUE);
    }
}
