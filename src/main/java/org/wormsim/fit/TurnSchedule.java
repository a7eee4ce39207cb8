package org.wormsim.fit;

import java.util.List;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.Motion;
import org.wormsim.features.MotionEvent;
import org.wormsim.features.TurnEvent;
import org.wormsim.model.WormConfig;

/**
 * When the simulated worm of a turn target ({@code --motion turn}) reverses and turns, on the
 * target's clock, and how long it runs ({@link TurnTargets}); read off the clip by {@link #of}: a
 * reversal where the clip's reversal before the turn starts, and the turn's forward wave where
 * that reversal ends, or, with no reversal before the turn, where the clip's turn motion state starts.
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
        return cfg.withCpg(cfg.cpg().withSchedules(rev, List.of(turnStartS(cfg))));
    }

    /** When {@code cfg}'s turn starts under this schedule: {@code cpg.turn.forwardAfterS} before {@link #forwardS}, s. */
    public double turnStartS(WormConfig cfg) {
        return forwardS - cfg.cpg().turn().forwardAfterS();
    }

    /**
     * The schedule of a clip whose motion states are {@code cf} and whose first turn event is
     * {@code turn}, run for {@code seconds}.
     */
    public static TurnSchedule of(ClipFeatures cf, TurnEvent turn, double seconds) {
        MotionEvent back = backwardBefore(cf, turn);
        return back == null ? new TurnSchedule(Double.NaN, turnStateAt(cf, turn), seconds)
                : new TurnSchedule(reversalStart(cf, back), back.endS(), seconds);
    }

    /** The last backward stretch that ends before the event's end, or null. */
    static MotionEvent backwardBefore(ClipFeatures cf, TurnEvent e) {
        MotionEvent last = null;
        for (MotionEvent m : cf.events()) {
            if (m.state() == Motion.BACKWARD && m.endS() <= e.endS()) {
                last = m;
            }
        }
        return last;
    }

    /**
     * The start of the reversal that {@code back} ends: the earliest backward stretch after the
     * last forward one before it (a reversal's backward run can be cut by a pause or a short stretch
     * of another state).
     */
    private static double reversalStart(ClipFeatures cf, MotionEvent back) {
        double start = back.startS();
        for (MotionEvent m : cf.events()) {
            if (m.startS() >= back.startS()) {
                break;
            }
            if (m.state() == Motion.FORWARD) {
                start = back.startS();
            } else if (m.state() == Motion.BACKWARD && start == back.startS()) {
                start = m.startS();
            }
        }
        return start;
    }

    /** The start of the turn motion state that overlaps the event, else the event's own start. */
    private static double turnStateAt(ClipFeatures cf, TurnEvent e) {
        for (MotionEvent m : cf.events()) {
            if (m.state() == Motion.TURN && m.startS() <= e.endS() && m.endS() >= e.startS()) {
                return Math.min(m.startS(), e.startS());
            }
        }
        return e.startS();
    }
}
