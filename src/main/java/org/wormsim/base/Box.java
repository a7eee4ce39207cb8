package org.wormsim.base;

/**
 * An axis-aligned pixel rectangle: columns x … x+w−1, rows y … y+h−1.
 *
 * @param x left column
 * @param y top row
 * @param w width, &gt; 0
 * @param h height, &gt; 0
 */
public record Box(int x, int y, int w, int h) {
    public Box {
        if (w <= 0 || h <= 0) {
            throw new IllegalArgumentException("box needs a positive size, got " + w + "x" + h);
        }
    }

    /** One past the last column. */
    public int right() {
        return x + w;
    }

    /** One past the last row. */
    public int bottom() {
        return y + h;
    }

    /** Grown by {@code m} pixels on every side, then clipped to {@code bounds}; null when nothing is left. */
    public Box grown(int m, Box bounds) {
        int x0 = Math.max(bounds.x, x - m);
        int y0 = Math.max(bounds.y, y - m);
        int x1 = Math.min(bounds.right(), right() + m);
        int y1 = Math.min(bounds.bottom(), bottom() + m);
        return x1 <= x0 || y1 <= y0 ? null : new Box(x0, y0, x1 - x0, y1 - y0);
    }

    /** True when {@code o} lies entirely inside this box. */
    public boolean contains(Box o) {
        return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom();
    }

    /** Shifted by (dx, dy). */
    public Box shifted(int dx, int dy) {
        return new Box(x + dx, y + dy, w, h);
    }

    /** Whether this box grown by {@code marginPx} on every side meets {@code o}. */
    public boolean meets(Box o, double marginPx) {
        return x - marginPx < o.right() && o.x < right() + marginPx && y - marginPx < o.bottom() && o.y < bottom() + marginPx;
    }

    /** The gap between this box and {@code o} (0 when they meet), px. */
    public double gapPx(Box o) {
        double dx = Math.max(0, Math.max(x - o.right(), o.x - right()));
        double dy = Math.max(0, Math.max(y - o.bottom(), o.y - bottom()));
        return Math.hypot(dx, dy);
    }

    /** The distance from point ({@code px}, {@code py}) to this box (0 inside), px. */
    public double distancePx(double px, double py) {
        double dx = Math.max(0, Math.max(x - px, px - right()));
        double dy = Math.max(0, Math.max(y - py, py - bottom()));
        return Math.hypot(dx, dy);
    }

    @Override
    public String toString() {
        return x + "," + y + "," + w + "," + h;
    }
}
