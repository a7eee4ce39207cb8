package org.wormsim.track;

/** How a track occupies a detection in a frame. */
public enum Role {
    /** The detection is this worm alone. */
    ALONE,
    /** The detection holds this worm touching one or more others (a touching group). */
    TOUCHING,
    /** The detection is a piece of this worm's body (e.g. a coiled worm seen as two blobs). */
    PART
}
