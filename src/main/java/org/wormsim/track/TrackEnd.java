package org.wormsim.track;

/** How a track ended. */
public enum TrackEnd {
    /** It was still open when the clip ended. */
    CLIP_END,
    /** It went unseen too long and its last box touched the field's edge. */
    FIELD_EDGE,
    /** It went unseen too long inside the field. */
    LOST,
    /** It was in a touching group whose parting was ambiguous, so its identity was given up. */
    SPLIT_AFTER_TOUCH
}
