package org.wormsim.control;

import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * Turns time and body state into muscle activations. Called at the control rate with
 * non-decreasing times; implementations may keep internal state (the CPG's shift register) but no
 * static state.
 */
public interface Controller {
    /**
     * @param timeS simulated time, s ≥ 0, non-decreasing between calls
     * @param state the body at that time (a proprioceptive controller reads it; the CPG does not);
     *     null for a controller whose {@link #readsBody} is false
     * @return activation of every muscle cell
     */
    MuscleActivations update(double timeS, BodyState state);

    /** Whether {@link #update} reads the body state; when false, callers may pass null and skip taking it. */
    default boolean readsBody() {
        return true;
    }

    /**
     * A fresh controller of the kind {@code config.controller()} names.
     *
     * @param phaseRad the CPG's head phase at the start, rad (a seeded run's); the proprioceptive
     *     controller has no clock and ignores it
     */
    static Controller of(WormConfig config, double phaseRad) {
        return switch (config.controller().kind()) {
            case CPG -> new CpgController(config.cpg(), phaseRad);
            case PROPRIOCEPTIVE -> new ProprioceptiveController(config.controller().proprioceptive(),
                    config.cpg().weights());
        };
    }
}
