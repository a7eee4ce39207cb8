package org.wormsim.track;

/** How a track started. */
public enum TrackStart {
    /** It was there in the first frame the tracker saw. */
    FIRST_FRAME,
    /** It entered at the field's edge. */
    FIELD_EDGE,
    /** It appeared inside the field (no track could claim its detection). */
    APPEARED,
    /** It came out of a touching group whose parting was ambiguous, so the identities were given up. */
    SPLIT_AFTER_TOUCH
}
