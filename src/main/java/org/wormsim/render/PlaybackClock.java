package org.wormsim.render;

/**
 * Turns render-loop wall time into a target simulated time: speed × wall time while running,
 * nothing while paused except explicit single steps. The simulation itself only ever advances in
 * whole fixed steps toward the target; the target never runs more than {@code maxLagS} ahead of the
 * simulation, so a physics slower than the chosen speed slows the playback instead of building an
 * ever longer backlog. Not thread-safe: used on the render thread.
 */
public final class PlaybackClock {
    private static final double[] SPEEDS = {0.05, 0.1, 0.25, 0.5, 1, 2, 4, 8, 16};
    private static final int REAL_TIME = 4;

    private final double stepS;
    private final double maxLagS;
    private int speedIndex = REAL_TIME;
    private boolean paused;
    private int pendingSteps;
    private double targetS;

    /**
     * @param stepS the simulation's fixed step, s
     * @param maxLagS how far the target may run ahead of the simulation, s
     */
    public PlaybackClock(double stepS, double maxLagS) {
        this.stepS = stepS;
        this.maxLagS = maxLagS;
    }

    /** Simulated seconds per wall-clock second. */
    public double speed() {
        return SPEEDS[speedIndex];
    }

    public void faster() {
        speedIndex = Math.min(SPEEDS.length - 1, speedIndex + 1);
    }

    public void slower() {
        speedIndex = Math.max(0, speedIndex - 1);
    }

    public boolean paused() {
        return paused;
    }

    public void togglePause() {
        paused = !paused;
        pendingSteps = 0;
    }

    /** Pauses (if running) and asks for one physics step. */
    public void singleStep() {
        if (!paused) {
            paused = true;
            pendingSteps = 0;
        }
        pendingSteps++;
    }

    /**
     * The simulated time to advance to after {@code wallS} seconds of wall time.
     *
     * @param simS the simulation's current time, s
     */
    public double target(double wallS, double simS) {
        if (paused) {
            targetS = simS + pendingSteps * stepS;
            pendingSteps = 0;
            return targetS;
        }
        targetS = Math.min(Math.max(targetS, simS) + Math.max(0, wallS) * speed(), simS + maxLagS);
        return targetS;
    }
}
