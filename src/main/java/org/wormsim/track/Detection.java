package org.wormsim.track;

import org.wormsim.base.Box;

/**
 * A worm-like region found in one frame: bounding box, centroid and area in the field's px;
 * atEdge: it touches the field's edge.
 *
 * @param box bounding box, in the field's px
 * @param xPx centroid column, px
 * @param yPx centroid row, px
 * @param areaPx area, px, &gt; 0
 * @param atEdge whether the region touches the field's edge
 */
public record Detection(Box box, double xPx, double yPx, int areaPx, boolean atEdge) {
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
