package org.wormsim.physics;

/** The simulation went numerically wrong; the message names the time and the segment or joint. */
public final class SimulationFailure extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final double timeS;

    public SimulationFailure(double timeS, String where) {
        super(String.format(java.util.Locale.ROOT, "simulation failed at t = %.4f s: %s", timeS, where));
        this.timeS = timeS;
    }

    public double timeS() {
        return timeS;
    }
}
