package org.wormsim.track;

import java.util.List;
import org.wormsim.base.Box;

/** Synthetic detections for the tracker's tests: worm-like boxes in a field, clipped at its edge, and merged blobs. */
final class Blobs {
    private Blobs() {
    }

    /** A worm of box {@code w} × {@code h} and area {@code areaPx} centred at (cx, cy), clipped to {@code field}; null when wholly outside. */
    static Detection worm(double cx, double cy, int w, int h, int areaPx, Box field) {
        int x0 = (int) Math.round(cx - w / 2.0);
        int y0 = (int) Math.round(cy - h / 2.0);
        int x1 = Math.min(field.right(), x0 + w);
        int y1 = Math.min(field.bottom(), y0 + h);
        x0 = Math.max(field.x(), x0);
        y0 = Math.max(field.y(), y0);
        if (x1 <= x0 || y1 <= y0) {
            return null;
        }
        Box b = new Box(x0, y0, x1 - x0, y1 - y0);
        int area = (int) Math.max(1, Math.round(areaPx * (double) (b.w() * b.h()) / (w * h)));
        boolean edge = b.x() == field.x() || b.y() == field.y() || b.right() == field.right() || b.bottom() == field.bottom();
        return new Detection(b, b.x() + b.w() / 2.0, b.y() + b.h() / 2.0, area, edge);
    }

    /** Overlapping worms seen as one blob: the union box, the area-weighted centroid, the areas' sum less {@code overlapFraction} of it. */
    static Detection merged(List<Detection> parts, double overlapFraction) {
        int x0 = Integer.MAX_VALUE;
        int y0 = Integer.MAX_VALUE;
        int x1 = Integer.MIN_VALUE;
        int y1 = Integer.MIN_VALUE;
        double sx = 0;
        double sy = 0;
        int area = 0;
        boolean edge = false;
        for (Detection d : parts) {
            x0 = Math.min(x0, d.box().x());
            y0 = Math.min(y0, d.box().y());
            x1 = Math.max(x1, d.box().right());
            y1 = Math.max(y1, d.box().bottom());
            sx += d.xPx() * d.areaPx();
            sy += d.yPx() * d.areaPx();
            area += d.areaPx();
            edge |= d.atEdge();
        }
        return new Detection(new Box(x0, y0, x1 - x0, y1 - y0), sx / area, sy / area,
                (int) Math.round(area * (1 - overlapFraction)), edge);
    }

    /** The placement of {@code trackId} with role other than PART in {@code ps}, or null. */
    static Placement of(List<Placement> ps, int trackId) {
        return ps.stream().filter(p -> p.trackId() == trackId && p.role() != Role.PART).findFirst().orElse(null);
    }
}
