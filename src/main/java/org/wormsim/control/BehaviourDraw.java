package org.wormsim.control;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.wormsim.model.Behaviour;

/**
 * The reversals and turns {@link Behaviour} draws, in time order, drawn as far as they are asked
 * for: forward crawling lasts an exponential time at the summed rate of reversals and turns, then
 * one of them starts (chosen in proportion to its rate); a reversal lasts an exponential time of
 * its mean and ends in a turn with its probability, else by reversing back; forward crawling
 * resumes when the reversal or the turn has ended. Drawn from {@link SplittableRandom} seeded with
 * {@code behaviour.seed()}, event by event, so the events up to any time are the same however far
 * the draw has gone. Each waiting time and reversal lasts at least {@value #MIN_S} s.
 */
final class BehaviourDraw {
    /** Shortest forward stretch or reversal drawn, s (two distinct times, never one). */
    static final double MIN_S = 0.01;

    private final Behaviour behaviour;
    private final double turnS;
    private final SplittableRandom random;
    private final List<Double> reversals = new ArrayList<>();
    private final List<Double> turns = new ArrayList<>();
    private double next;

    /** @param turnS how long a turn lasts, s */
    BehaviourDraw(Behaviour behaviour, double turnS) {
        this.behaviour = behaviour;
        this.turnS = turnS;
        this.random = new SplittableRandom(behaviour.seed());
        this.next = nextStart(0);
    }

    /** Draws every event starting at or before {@code timeS}; whether any was added. */
    boolean extendTo(double timeS) {
        boolean added = false;
        double rev = behaviour.reversalsPerMin();
        while (next <= timeS) {
            added = true;
            double resume;
            if (random.nextDouble() * (rev + behaviour.turnsPerMin()) < rev) {
                reversals.add(next);
                double end = next + Math.max(MIN_S, exponential(1 / behaviour.meanReversalS()));
                if (random.nextDouble() < behaviour.turnAfterReversal()) {
                    turns.add(end);
                    resume = end + turnS;
                } else {
                    reversals.add(end);
                    resume = end;
                }
            } else {
                turns.add(next);
                resume = next + turnS;
            }
            next = nextStart(resume);
        }
        return added;
    }

    List<Double> reversals() {
        return List.copyOf(reversals);
    }

    List<Double> turns() {
        return List.copyOf(turns);
    }

    /** The start of the next event after forward crawling from {@code from}; ∞ when nothing is drawn. */
    private double nextStart(double from) {
        double rate = (behaviour.reversalsPerMin() + behaviour.turnsPerMin()) / 60;
        return rate > 0 ? from + Math.max(MIN_S, exponential(rate)) : Double.POSITIVE_INFINITY;
    }

    /** An exponential variate of rate {@code ratePerS}, s (inversion of 1 − U, U in [0, 1)). */
    private double exponential(double ratePerS) {
        return -Math.log1p(-random.nextDouble()) / ratePerS;
    }
}
