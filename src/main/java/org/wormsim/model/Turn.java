package org.wormsim.model;

/**
 * The shape of the CPG's own omega turns ({@code cpg.omegaTurns}; docs/MODEL.md §4): over a turn
 * every joint's weighted CPG drive is blended toward full drive of one side,
 * (1 − e) w_k a_k + e·σ with σ = +1 ventral, −1 dorsal, and e = depth · sin²(π τ / D) at
 * time τ into the turn of duration D, reaching joint k k CPG ticks after the head, as the wave
 * does: the body bends into a C, the large-amplitude third "eigenworm" of Stephens et al. (PLoS
 * Comput Biol 4, e1000028, 2008) with which omega turns are made, from the head back, and the head
 * leaves it first.
 *
 * @param depth e's peak, the share of the head's drive given to the turn's side, in [0, 1]
 * @param side the side the body bends toward
 * @param durationS D, s
 */
public record Turn(double depth, BodySide side, double durationS) {
    public Turn {
        Check.range("depth", depth, 0, 1, "the share of the head's drive the turn takes");
        Check.present("side", side);
        Check.range("durationS", durationS, 0.01, 600, "from a twitch to ten minutes");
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
