package org.wormsim.model;

import java.util.List;
import org.wormsim.base.ConfigException;

/**
 * Central pattern generator parameters (docs/MODEL.md §4, Table 3).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param wavelengthJoints λ, joints per period of the oscillator
 * @param intervalMs Δt_cpg between ticks, ms
 * @param weights synaptic weight w_k of each joint, head first, each in [0, 1]
 * @param direction which way the wave travels at the start: {@code FORWARD} (head → tail, the
 *     paper's) or {@code BACKWARD} (tail → head)
 * @param reversals times at which the direction flips, s, increasing, each in (0, 86400] (empty: none)
 * @param omegaTurns times at which an omega turn of the shape {@code turn} starts, s, increasing,
 *     each in (0, 86400] and after the previous turn has ended (empty: none); a turn starts a
 *     forward wave ({@code turn.forwardAfterS} after its start), ending a reversal as real worms'
 *     omega turns do (docs/MODEL.md §4)
 * @param turn the shape of those turns
 * @param behaviour reversals and turns drawn at random instead ({@link Behaviour}); with any rate
 *     above 0, {@code reversals} and {@code omegaTurns} must be empty
 */
public record Cpg(double wavelengthJoints, double intervalMs, List<Double> weights, Direction direction,
        List<Double> reversals, List<Double> omegaTurns, Turn turn, Behaviour behaviour) {
    /** Latest reversal time, s: the longest run simulate accepts. */
    public static final double MAX_REVERSAL_S = 86_400;

    public Cpg {
        Check.range("wavelengthJoints", wavelengthJoints, 1, 1000, "from one joint to 40 bodies of 25 joints");
        Check.range("intervalMs", intervalMs, 1, 10_000,
                "a tick per 1 ms is faster than any muscle follows; one per 10 s is no locomotion");
        weights = Check.present("weights", weights);
        for (int i = 0; i < weights.size(); i++) {
            Check.range("weights[" + i + "]", weights.get(i), 0, 1, "a weight scales the CPG's drive of its joint");
        }
        Check.present("direction", direction);
        reversals = times("reversals", reversals, 0);
        Check.present("turn", turn);
        omegaTurns = times("omegaTurns", omegaTurns, turn.durationS());
        Check.present("behaviour", behaviour);
        if (behaviour.drawn() && !(reversals.isEmpty() && omegaTurns.isEmpty())) {
            throw new ConfigException("behaviour", "draws reversals and turns at its rates; schedule them in reversals and"
                    + " omegaTurns or draw them, not both (set the rates to 0 or empty the lists)");
        }
    }

    /** Checks a schedule: each time in (0, {@link #MAX_REVERSAL_S}], at least {@code apartS} after the one before. */
    private static List<Double> times(String field, List<Double> times, double apartS) {
        times = Check.present(field, times);
        for (int i = 0; i < times.size(); i++) {
            double r = Check.range(field + "[" + i + "]", times.get(i), 0, MAX_REVERSAL_S,
                    "a time within the longest run, one day");
            if (r == 0) {
                throw new ConfigException(field + "[" + i + "]", "must be > 0 (the run starts in its direction), got 0");
            }
            if (i > 0 && !(times.get(i) > times.get(i - 1) + apartS)) {
                throw new ConfigException(field + "[" + i + "]", "must be later than " + field + "[" + (i - 1) + "] ("
                        + times.get(i - 1) + " s)" + (apartS > 0 ? " plus turn.durationS (" + apartS + " s)" : "")
                        + ", got " + times.get(i));
            }
        }
        return times;
    }

    /** The shape of a turn when none is configured: full ventral drive at its peak, 4 s long (docs/MODEL.md §4). */
    public static final Turn DEFAULT_TURN = new Turn(1, BodySide.VENTRAL, 4);

    /** The paper's forward CPG without reversals or turns. */
    public Cpg(double wavelengthJoints, double intervalMs, List<Double> weights) {
        this(wavelengthJoints, intervalMs, weights, Direction.FORWARD, List.of(), List.of(), DEFAULT_TURN, Behaviour.NONE);
    }

    /** Period of the wave λ·Δt, seconds. */
    public double periodS() {
        return wavelengthJoints * intervalMs / 1000.0;
    }

    public double weight(int joint) {
        return weights.get(joint);
    }

    /**
     * The direction in force at time {@code timeS}: the start direction, flipped at each reversal
     * and set forward {@code turn.forwardAfterS} after each turn's start, up to then.
     */
    public Direction directionAt(double timeS) {
        double after = turn.forwardAfterS();
        int turns = atMost(omegaTurns, timeS - after);
        int flips = atMost(reversals, timeS);
        if (turns == 0) {
            return flips % 2 == 0 ? direction : direction.flipped();
        }
        // the last turn set the wave forward; reversals at or after that instant (a tie counts after it) flip it since
        int since = flips - below(reversals, omegaTurns.get(turns - 1) + after);
        return since % 2 == 0 ? Direction.FORWARD : Direction.BACKWARD;
    }

    /** The turn envelope e at {@code timeS} ({@link Turn#envelope}), 0 outside every turn. */
    public double turnAt(double timeS) {
        // turns do not overlap (each starts after the one before has ended): only the last start up to now can hold it
        int i = atMost(omegaTurns, timeS);
        return i == 0 ? 0 : turn.envelope(timeS - omegaTurns.get(i - 1));
    }

    /** How many of the increasing {@code times} are at most {@code t} (binary search: called every control step). */
    private static int atMost(List<Double> times, double t) {
        int lo = 0;
        int hi = times.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (times.get(mid) <= t) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** How many of the increasing {@code times} are below {@code t}. */
    private static int below(List<Double> times, double t) {
        int lo = 0;
        int hi = times.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (times.get(mid) < t) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** The same CPG with other weights. */
    public Cpg withWeights(List<Double> w) {
        return new Cpg(wavelengthJoints, intervalMs, w, direction, reversals, omegaTurns, turn, behaviour);
    }

    /** The same CPG with these schedules (drawn ones, {@link Behaviour}) and nothing left to draw. */
    public Cpg withSchedules(List<Double> reversalTimes, List<Double> turnTimes) {
        return new Cpg(wavelengthJoints, intervalMs, weights, direction, reversalTimes, turnTimes, turn, Behaviour.NONE);
    }
}
