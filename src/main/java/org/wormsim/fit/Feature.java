package org.wormsim.fit;

/**
 * The features the objective compares (docs/FIT.md), each measured by the feature code of
 * docs/FEATURES.md on simulated and target skeletons alike. Scalars carry one value per target;
 * profiles one value per joint.
 */
public enum Feature {
    /** Body-wave frequency, Hz. */
    FREQUENCY("frequency", "frequency_hz", false),
    /** Body-wave wavelength along the body, body lengths. */
    WAVELENGTH("wavelength", "wavelength_body_lengths", false),
    /** Mean amplitude, % of body length. */
    AMPLITUDE("amplitude", "amplitude_pct", false),
    /** Mean forward velocity of the centroid on the plate, µm/s. */
    SPEED("speed", "forward_speed_um_per_s", false),
    /**
     * Mean forward velocity of the centroid on the plate over the mean body length, body lengths/s:
     * a clip in pixels gives it without a pixel size.
     */
    SPEED_L("speed_l", "forward_speed_body_lengths_per_s", false),
    /** Standard deviation over time of each joint's bend, rad. */
    BEND("bend", "bend_sd_rad", true),
    /** Standard deviation over time of each joint's angular velocity, rad/s. */
    ANGULAR_VELOCITY("angvel", "angvel_sd_rad_per_s", true),
    /**
     * Mean distance of a replay's centroid path from the real one after the best rigid alignment,
     * body lengths (a skeleton or WCON target with {@code --motion path}; docs/FIT.md).
     */
    PATH("path", "path_error_body_lengths", false),
    /**
     * Time from the end of the reversal before a turn to the turn event's start (the head meets
     * the body), s (a {@code --motion turn} target; docs/FIT.md "Turn targets").
     */
    TURN_LAG("turn_lag", "turn_lag_s", false),
    /** The first turn event's duration, s. */
    TURN_DURATION("turn_duration", "turn_duration_s", false),
    /** The first turn event's bend depth, degrees. */
    TURN_DEPTH("turn_depth", "turn_depth_deg", false),
    /** The size of the first turn event's reorientation, degrees. */
    TURN_REORIENTATION("turn_reorientation", "turn_reorientation_deg", false);

    private final String shortName;
    private final String column;
    private final boolean profile;

    Feature(String shortName, String column, boolean profile) {
        this.shortName = shortName;
        this.column = column;
        this.profile = profile;
    }

    /** The name used by {@code --weight} and in reports. */
    public String shortName() {
        return shortName;
    }

    /** The name with its unit, used in literature JSON and in CSV columns. */
    public String column() {
        return column;
    }

    /** Whether the feature is read off a turn target's turn event. */
    public boolean turn() {
        return this == TURN_LAG || this == TURN_DURATION || this == TURN_DEPTH || this == TURN_REORIENTATION;
    }

    /** Whether the feature has one value per joint. */
    public boolean profile() {
        return profile;
    }

    /** The feature called {@code name} (short name or column name); null if none. */
    public static Feature named(String name) {
        for (Feature f : values()) {
            if (f.shortName.equals(name) || f.column.equals(name)) {
                return f;
            }
        }
        return null;
    }
}
