package org.wormsim.model;

/** Which way the CPG's wave travels along the body. */
public enum Direction {
    /** Head → tail: the worm crawls forward (head first). */
    FORWARD,
    /** Tail → head: the worm crawls backward (tail first). */
    BACKWARD;

    /** The other direction. */
    public Direction flipped() {
        return this == FORWARD ? BACKWARD : FORWARD;
    }
}
