package org.wormsim.model;

import java.util.List;
import org.wormsim.base.ConfigException;

/**
 * Central pattern generator parameters (docs/MODEL.md §4, Table 3).
 *
 * @param wavelengthJoints λ, joints per period of the oscillator, &gt; 0
 * @param intervalMs Δt_cpg between ticks, ms, &gt; 0
 * @param weights synaptic weight w_k of each joint, head first, each in [0, 1]
 * @param direction which way the wave travels at the start: {@code FORWARD} (head → tail, the
 *     paper's) or {@code BACKWARD} (tail → head)
 * @param reversals times at which the direction flips, s, increasing, each &gt; 0 (empty: none)
 */
public record Cpg(double wavelengthJoints, double intervalMs, List<Double> weights, Direction direction,
        List<Double> reversals) {
    public Cpg {
        Check.positive("wavelengthJoints", wavelengthJoints);
        Check.positive("intervalMs", intervalMs);
        weights = Check.present("weights", weights);
        for (int i = 0; i < weights.size(); i++) {
            Check.range("weights[" + i + "]", weights.get(i), 0, 1);
        }
        Check.present("direction", direction);
        reversals = Check.present("reversals", reversals);
        for (int i = 0; i < reversals.size(); i++) {
            Check.positive("reversals[" + i + "]", reversals.get(i));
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
