package org.wormsim.model;

/**
 * The shape of the CPG's own omega turns ({@code cpg.omegaTurns}; docs/MODEL.md §4): over a turn
 * every joint's weighted CPG drive is blended toward full drive of one side,
 * (1 − e) w_k a_k + e·σ with σ = +1 ventral, −1 dorsal, and e = depth · sin²(π τ / D) at
 * time τ into the turn of duration D, reaching joint k k CPG ticks after the head, as the wave
 * does: the body bends into a C, the large-amplitude third "eigenworm" of Stephens et al. (PLoS
 * Comput Biol 4, e1000028, 2008) with which omega turns are made, from the head back, and the head
 * leaves it first. The turn's forward wave may start {@code forwardAfterS} after the turn itself,
 * so that a reversal's backward wave runs on while the bend begins, as a real worm's head swings
 * into its omega turn before its reversal ends.
 *
 * @param depth e's peak, the share of the head's drive given to the turn's side, in [0, 1]
 * @param side the side the body bends toward
 * @param durationS D, s
 * @param forwardAfterS how long after the turn's start its forward wave starts, s, in [0, 600]
 */
public record Turn(double depth, BodySide side, double durationS, double forwardAfterS) {
    public Turn {
        Check.range("depth", depth, 0, 1, "the share of the head's drive the turn takes");
        Check.present("side", side);
        Check.range("durationS", durationS, 0.01, 600, "from a twitch to ten minutes");
        Check.range("forwardAfterS", forwardAfterS, 0, 600, "up to ten minutes, as a turn's duration");
    }

    /** A turn whose forward wave starts with it. */
    public Turn(double depth, BodySide side, double durationS) {
        this(depth, side, durationS, 0);
    }

    /** e at {@code sinceStartS} into the turn: depth · sin²(π τ / D) inside it, 0 outside. */
    public double envelope(double sinceStartS) {
        if (!(sinceStartS >= 0) || sinceStartS > durationS) {
            return 0;
        }
        double s = Math.sin(Math.PI * sinceStartS / durationS);
        return depth * s * s;
    }
}
