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
 */
public record Cpg(double wavelengthJoints, double intervalMs, List<Double> weights, Direction direction,
        List<Double> reversals) {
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
        reversals = Check.present("reversals", reversals);
        for (int i = 0; i < reversals.size(); i++) {
            double r = Check.range("reversals[" + i + "]", reversals.get(i), 0, MAX_REVERSAL_S,
                    "a time within the longest run, one day");
            if (r == 0) {
                throw new ConfigException("reversals[" + i + "]", "must be > 0 (the run starts in its direction), got 0");
            }
            if (i > 0 && !(reversals.get(i) > reversals.get(i - 1))) {
                throw new ConfigException("reversals[" + i + "]", "must be later than reversals[" + (i - 1) + "] ("
                        + reversals.get(i - 1) + " s), got " + reversals.get(i));
            }
        }
    }

    /** The paper's forward CPG without reversals. */
    public Cpg(double wavelengthJoints, double intervalMs, List<Double> weights) {
        this(wavelengthJoints, intervalMs, weights, Direction.FORWARD, List.of());
    }

    /** Period of the wave λ·Δt, seconds. */
    public double periodS() {
        return wavelengthJoints * intervalMs / 1000.0;
    }

    public double weight(int joint) {
        return weights.get(joint);
    }

    /** The direction in force at time {@code timeS}: the start direction flipped once per reversal up to then. */
    public Direction directionAt(double timeS) {
        Direction d = direction;
        for (double r : reversals) {
            if (r <= timeS) {
                d = d.flipped();
            }
        }
        return d;
    }

    /** The same CPG with other weights. */
    public Cpg withWeights(List<Double> w) {
        return new Cpg(wavelengthJoints, intervalMs, w, direction, reversals);
    }
}
