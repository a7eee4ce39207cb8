package org.wormsim.skeleton;

/**
 * One frame of a body file: the analyzer's verdict and, when {@link FrameStatus#OK}, the ordered
 * centre-line pixel path between the two ends (either end first until a head is known).
 *
 * @param index frame index in the source, ≥ 0
 * @param timeS timestamp, s
 * @param status verdict
 * @param pathPx the path in full-frame pixel coordinates (pixel centres of the thinned line, then
 *     sub-pixel points out to the body's tips), or null unless ok
 */
public record BodyFrame(int index, double timeS, FrameStatus status, Spine pathPx) {
    public BodyFrame {
        if (index < 0) {
            throw new IllegalArgumentException("frame index must be >= 0, got " + index);
        }
        if ((status == FrameStatus.OK) != (pathPx != null)) {
            throw new IllegalArgumentException("frame " + index + ": a path goes with status ok and only with it");
        }
    }

    public boolean ok() {
        return status == FrameStatus.OK;
    }
}
