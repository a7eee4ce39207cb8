package org.wormsim.fit;

import java.util.List;
import org.wormsim.model.WormConfig;

/**
 * When the simulated worm of a turn target ({@code --motion turn}) reverses and turns, on the
 * target's clock, and how long it runs ({@link TurnTargets}).
 *
 * @param reversalS the reversal's start, s, or NaN for a turn without one
 * @param forwardS when the model's turn sets its wave forward (the reversal's end), s: the turn
 *     itself starts {@code cpg.turn.forwardAfterS} before it
 * @param seconds the run's length, s: to the end of the target's last frame
 */
public record TurnSchedule(double reversalS, double forwardS, double seconds) {
    public TurnSchedule {
        if (!(forwardS >= 0) || !(seconds > forwardS) || !(Double.isNaN(reversalS) || reversalS >= 0 && reversalS < forwardS)) {
            throw new IllegalArgumentException("bad turn schedule " + reversalS + ", " + forwardS + ", " + seconds);
        }
    }

    /**
     * {@code cfg} with this schedule in place of its own reversals, turns and drawn behaviour: its
     * turn starts {@code cpg.turn.forwardAfterS} before {@link #forwardS}.
     *
     * @throws org.wormsim.base.ConfigException when that start is not after 0
     */
    public WormConfig applyTo(WormConfig cfg) {
        List<Double> rev = Double.isNaN(reversalS) ? List.of() : List.of(reversalS);
        double start = forwardS - cfg.cpg().turn().forwardAfterS();
        return cfg.withCpg(cfg.cpg().withSchedules(rev, List.of(start)));
    }
}
