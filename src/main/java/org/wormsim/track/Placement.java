package org.wormsim.track;

/**
 * One track's place in one frame: the index of its detection in that frame's list, and how it
 * occupies it.
 *
 * @param trackId the track's id, ≥ 1
 * @param detection index into the frame's detection list, ≥ 0
 * @param role how the track occupies the detection
 */
public record Placement(int trackId, int detection, Role role) {
    public Placement {
        if (trackId < 1) {
            throw new IllegalArgumentException("trackId must be >= 1, got " + trackId);
        }
        if (detection < 0) {
            throw new IllegalArgumentException("detection must be >= 0, got " + detection);
        }
        if (role == null) {
            throw new IllegalArgumentException("role must not be null");
        }
    }
}
