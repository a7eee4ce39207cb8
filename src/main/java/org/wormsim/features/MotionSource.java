package org.wormsim.features;

/** What a clip's motion states were read from (docs/FEATURES.md, "Motion states"). */
public enum MotionSource {
    /** The centroid's travel over the agar, its direction checked against the body wave's. */
    CENTROID("the centroid's travel, checked against the body wave"),
    /**
     * The body wave's direction alone (head → tail forward): the clip is in the camera's frame and its
     * centroid stays put while the wave travels, so the camera follows the worm and its speed is unknown.
     */
    BODY_WAVE("the body wave's direction (the camera follows the worm; speed unknown)");

    private final String description;

    MotionSource(String description) {
        this.description = description;
    }

    /** In words, for summaries. */
    public String description() {
        return description;
    }
}
