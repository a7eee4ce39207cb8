package org.wormsim.skeleton;

/**
 * One frame of a body file: the analyzer's verdict and, when {@link FrameStatus#OK}, the ordered
 * centre-line pixel path between the two ends (either end first until a head is known), and, when
 * stage motion was measured, where the frame lies on the plate.
 *
 * @param index frame index in the source, ≥ 0
 * @param timeS timestamp, s
 * @param status verdict
 * @param pathPx the path in full-frame pixel coordinates (pixel centres of the thinned line, then
 *     sub-pixel points out to the body's tips), or null unless ok
 * @param stageXPx plate x of the frame's pixel (0, 0), px: plate = image + stage; NaN when unknown
 * @param stageYPx plate y likewise, NaN exactly when {@code stageXPx} is
 */
public record BodyFrame(int index, double timeS, FrameStatus status, Spine pathPx, double stageXPx, double stageYPx) {
    public BodyFrame {
        if (index < 0) {
            throw new IllegalArgumentException("frame index must be >= 0, got " + index);
        }
        if ((status == FrameStatus.OK) != (pathPx != null)) {
            throw new IllegalArgumentException("frame " + index + ": a path goes with status ok and only with it");
        }
        if (Double.isNaN(stageXPx) != Double.isNaN(stageYPx) || Double.isInfinite(stageXPx)
                || Double.isInfinite(stageYPx)) {
            throw new IllegalArgumentException("frame " + index + ": stage position must be both finite or both NaN");
        }
    }

    /** A frame without a stage position. */
    public BodyFrame(int index, double timeS, FrameStatus status, Spine pathPx) {
        this(index, timeS, status, pathPx, Double.NaN, Double.NaN);
    }

    public boolean ok() {
        return status == FrameStatus.OK;
    }

    /** Whether the frame's position on the plate is known. */
    public boolean hasStage() {
        return !Double.isNaN(stageXPx);
    }

    /** The same frame with another verdict and path, keeping the stage position. */
    public BodyFrame with(FrameStatus newStatus, Spine newPath) {
        return new BodyFrame(index, timeS, newStatus, newPath, stageXPx, stageYPx);
    }
}
