package org.wormsim.model;

/**
 * Reversals and turns of the CPG's own drawn at random instead of scheduled (docs/MODEL.md §4):
 * while the worm crawls forward, reversals and turns start as Poisson processes at their rates; a
 * reversal lasts an exponentially distributed time of mean {@code meanReversalS}, and ends in an
 * omega turn with probability {@code turnAfterReversal} (the escape sequence: reversal → omega →
 * forward) or else by reversing back; a turn lasts {@code cpg.turn.durationS}. The draws come from
 * {@code seed}, so a config gives the same behaviour every time; all rates 0 (the default) draws
 * nothing.
 *
 * @param reversalsPerMin rate of reversals while crawling forward, per minute
 * @param turnsPerMin rate of turns while crawling forward, per minute
 * @param meanReversalS mean duration of a reversal, s
 * @param turnAfterReversal probability that a reversal ends in a turn, in [0, 1]
 * @param seed the draws' seed, in [1, 10⁹]
 */
public record Behaviour(double reversalsPerMin, double turnsPerMin, double meanReversalS, double turnAfterReversal,
        int seed) {
    /** Nothing drawn. */
    public static final Behaviour NONE = new Behaviour(0, 0, 3, 0, 1);

    public Behaviour {
        Check.range("reversalsPerMin", reversalsPerMin, 0, 60, "at most one a second");
        Check.range("turnsPerMin", turnsPerMin, 0, 60, "at most one a second");
        Check.range("meanReversalS", meanReversalS, 0.1, 600, "from a twitch to ten minutes");
        Check.range("turnAfterReversal", turnAfterReversal, 0, 1, "a probability");
        Check.range("seed", seed, 1, 1e9, "a seed of the draws");
    }

    /** Whether anything is drawn. */
    public boolean drawn() {
        return reversalsPerMin > 0 || turnsPerMin > 0;
    }
}
