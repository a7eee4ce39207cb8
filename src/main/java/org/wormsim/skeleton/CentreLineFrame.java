package org.wormsim.skeleton;

/**
 * One frame of a clip's centre lines (a line of a centre-line file): the analyzer's verdict and,
 * when it has a line ({@link FrameStatus#hasLine()}: ok, or coiled and fitted), the ordered
 * centre-line pixel path between the two ends (either end first until a head is known), and, when
 * stage motion was measured, where the frame lies on the plate.
 *
 * @param index frame index in the source, ≥ 0
 * @param timeS timestamp, s
 * @param status verdict
 * @param pathPx the path in full-frame pixel coordinates (pixel centres of the thinned line, then
 *     sub-pixel points out to the body's tips; on coiled frames the fitted line), exactly when the
 *     status has a line
 * @param stageXPx plate x of the frame's pixel (0, 0), px: plate = image + stage; NaN when unknown
 * @param stageYPx plate y likewise, NaN exactly when {@code stageXPx} is
 * @param firstWidthPx the body's width near the path's first end (mean over {@value #WIDTH_FROM} …
 *     {@value #WIDTH_TO} of its length from that end), px; NaN when not measured (only ok frames have it)
 * @param lastWidthPx the same near the last end, NaN exactly when {@code firstWidthPx} is
 * @param residual on frames of the pose fit ({@link FrameStatus#fitted()}: coiled, unresolved) the
 *     fraction of the worm's pixels the fitted body leaves unexplained plus the drawn body's pixels
 *     on background, over the worm's pixels, ≥ 0; NaN on every other frame
 */
public record CentreLineFrame(int index, double timeS, FrameStatus status, Spine pathPx, double stageXPx, double stageYPx,
        double firstWidthPx, double lastWidthPx, double residual) {
    /** Start of the stretch near each end where the end widths are measured, fraction of the length. */
    public static final double WIDTH_FROM = 0.05;
    /** End of that stretch. */
    public static final double WIDTH_TO = 0.15;

    public CentreLineFrame {
        if (index < 0) {
            throw new IllegalArgumentException("frame index must be >= 0, got " + index);
        }
        if (status.hasLine() != (pathPx != null)) {
            throw new IllegalArgumentException("frame " + index + ": a path goes with status ok or coiled and only with them");
        }
        if (status.fitted() != (residual >= 0 && residual < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("frame " + index + ": a residual >= 0 goes with status coiled or unresolved"
                    + " and only with them, got " + residual);
        }
        if (Double.isNaN(stageXPx) != Double.isNaN(stageYPx) || Double.isInfinite(stageXPx)
                || Double.isInfinite(stageYPx)) {
            throw new IllegalArgumentException("frame " + index + ": stage position must be both finite or both NaN");
        }
        if (Double.isNaN(firstWidthPx) != Double.isNaN(lastWidthPx) || !(Double.isNaN(firstWidthPx) || pathPx != null
                && firstWidthPx >= 0 && lastWidthPx >= 0 && Double.isFinite(firstWidthPx + lastWidthPx))) {
            throw new IllegalArgumentException("frame " + index + ": end widths must be both NaN, or both >= 0 on a path");
        }
    }

    /** A frame without a fit residual. */
    public CentreLineFrame(int index, double timeS, FrameStatus status, Spine pathPx, double stageXPx, double stageYPx,
            double firstWidthPx, double lastWidthPx) {
        this(index, timeS, status, pathPx, stageXPx, stageYPx, firstWidthPx, lastWidthPx, Double.NaN);
    }

    /** A frame with a centre line, without stage position or end widths. */
    public static CentreLineFrame of(int index, double timeS, Spine pathPx) {
        return new CentreLineFrame(index, timeS, FrameStatus.OK, pathPx);
    }

    /** A frame without a centre line: the verdict {@code status} (not ok) says why. */
    public static CentreLineFrame without(int index, double timeS, FrameStatus status) {
        return new CentreLineFrame(index, timeS, status, null);
    }

    /** A frame without end widths. */
    public CentreLineFrame(int index, double timeS, FrameStatus status, Spine pathPx, double stageXPx, double stageYPx) {
        this(index, timeS, status, pathPx, stageXPx, stageYPx, Double.NaN, Double.NaN);
    }

    /** A frame without a stage position. */
    public CentreLineFrame(int index, double timeS, FrameStatus status, Spine pathPx) {
        this(index, timeS, status, pathPx, Double.NaN, Double.NaN);
    }

    /** Whether the clean path found the centre line (status ok); coiled frames have a line too, see {@link #hasLine()}. */
    public boolean ok() {
        return status == FrameStatus.OK;
    }

    /** Whether the frame has a centre line: ok, or coiled and fitted. */
    public boolean hasLine() {
        return status.hasLine();
    }

    /**
     * This frame as the pose fit left it: {@link FrameStatus#COILED} with the fitted {@code path},
     * or {@link FrameStatus#UNRESOLVED} without one when {@code path} is null; its residual, its
     * stage position kept, no end widths.
     */
    public CentreLineFrame fitted(Spine path, double fitResidual) {
        return new CentreLineFrame(index, timeS, path == null ? FrameStatus.UNRESOLVED : FrameStatus.COILED, path,
                stageXPx, stageYPx, Double.NaN, Double.NaN, fitResidual);
    }

    /**
     * This clean frame as the pose fit left it when its path had a thin end or an end that jumped: {@link
     * FrameStatus#REFITTED} with the fitted {@code path}, or {@link FrameStatus#UNRESOLVED} without
     * one when {@code path} is null; as {@link #fitted} otherwise.
     */
    public CentreLineFrame refitted(Spine path, double fitResidual) {
        return new CentreLineFrame(index, timeS, path == null ? FrameStatus.UNRESOLVED : FrameStatus.REFITTED, path,
                stageXPx, stageYPx, Double.NaN, Double.NaN, fitResidual);
    }

    /** This frame at plate position (x, y), px (plate = image + stage). */
    public CentreLineFrame withStage(double xPx, double yPx) {
        return new CentreLineFrame(index, timeS, status, pathPx, xPx, yPx, firstWidthPx, lastWidthPx, residual);
    }

    /** This frame without a plate position. */
    public CentreLineFrame withoutStage() {
        return withStage(Double.NaN, Double.NaN);
    }

    /** This frame with the body's widths near the path's first and last end, px. */
    public CentreLineFrame withEndWidths(double firstPx, double lastPx) {
        return new CentreLineFrame(index, timeS, status, pathPx, stageXPx, stageYPx, firstPx, lastPx, residual);
    }

    /** Whether the frame's position on the plate is known. */
    public boolean hasStage() {
        return !Double.isNaN(stageXPx);
    }

    /** Whether the body's width near each end is known. */
    public boolean hasEndWidths() {
        return !Double.isNaN(firstWidthPx);
    }

    /**
     * The same frame with another verdict and path, keeping the stage position, the end widths
     * when the new path has the same ends in the same order, and the residual when the new verdict
     * is one of the pose fit's.
     */
    public CentreLineFrame with(FrameStatus newStatus, Spine newPath) {
        boolean same = newPath != null && pathPx != null && newPath.size() == pathPx.size()
                && newPath.x(0) == pathPx.x(0) && newPath.y(0) == pathPx.y(0);
        double res = newStatus.fitted() ? residual : Double.NaN;
        return same ? new CentreLineFrame(index, timeS, newStatus, newPath, stageXPx, stageYPx, firstWidthPx, lastWidthPx, res)
                : new CentreLineFrame(index, timeS, newStatus, newPath, stageXPx, stageYPx, Double.NaN, Double.NaN, res);
    }

    /** This frame with its path in the other order (and its end widths swapped). */
    public CentreLineFrame reversed() {
        return new CentreLineFrame(index, timeS, status, pathPx == null ? null : pathPx.reversed(), stageXPx, stageYPx,
                lastWidthPx, firstWidthPx, residual);
    }
}
