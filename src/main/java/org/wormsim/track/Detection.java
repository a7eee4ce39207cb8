package org.wormsim.track;

import org.wormsim.base.Box;

/**
 * A region found in one frame: bounding box, centroid and area in the field's px; whether it
 * touches the field's edge; and whether it is shaped like a worm. Any region may continue a track
 * (a worm curled into a blob is still that worm), only a worm-shaped one starts one.
 *
 * @param box bounding box, in the field's px
 * @param xPx centroid column, px
 * @param yPx centroid row, px
 * @param areaPx area, px, &gt; 0
 * @param atEdge whether the region touches the field's edge
 * @param wormShaped whether it is shaped like a worm, so that it may start a track
 */
public record Detection(Box box, double xPx, double yPx, int areaPx, boolean atEdge, boolean wormShaped) {
    /** A worm-shaped region. */
    public Detection(Box box, double xPx, double yPx, int areaPx, boolean atEdge) {
        this(box, xPx, yPx, areaPx, atEdge, true);
    }

    public Detection {
        if (box == null) {
            throw new IllegalArgumentException("box must not be null");
        }
        if (!Double.isFinite(xPx)) {
            throw new IllegalArgumentException("xPx must be finite, got " + xPx);
        }
        if (!Double.isFinite(yPx)) {
            throw new IllegalArgumentException("yPx must be finite, got " + yPx);
        }
        if (areaPx <= 0) {
            throw new IllegalArgumentException("areaPx must be > 0, got " + areaPx);
        }
    }
}
