package org.wormsim.skeleton;

import java.util.Arrays;

/** An ordered polyline of 2D points (x then y, interleaved); immutable. Units are the caller's. */
public final class Spine {
    private final double[] xy;

    private Spine(double[] xy) {
        this.xy = xy;
    }

    /** From interleaved x, y coordinates; copied; at least one point, all finite. */
    public static Spine of(double[] xy) {
        if (xy.length < 2 || xy.length % 2 != 0) {
            throw new IllegalArgumentException("a spine needs an even number (≥ 2) of coordinates, got " + xy.length);
        }
        for (double v : xy) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("spine coordinate is not finite: " + v);
            }
        }
        return new Spine(xy.clone());
    }

    public int size() {
        return xy.length / 2;
    }

    public double x(int i) {
        return xy[2 * i];
    }

    public double y(int i) {
        return xy[2 * i + 1];
    }

    /** Interleaved coordinates, a copy. */
    public double[] toArray() {
        return xy.clone();
    }

    /** Polyline length, sum of distances between consecutive points. */
    public double length() {
        double s = 0;
        for (int i = 1; i < size(); i++) {
            s += Math.hypot(x(i) - x(i - 1), y(i) - y(i - 1));
        }
        return s;
    }

    /** The same points in the opposite order. */
    public Spine reversed() {
        double[] r = new double[xy.length];
        int n = size();
        for (int i = 0; i < n; i++) {
            r[2 * i] = xy[2 * (n - 1 - i)];
            r[2 * i + 1] = xy[2 * (n - 1 - i) + 1];
        }
        return new Spine(r);
    }

    /** Every point moved by (dx, dy). */
    public Spine translated(double dx, double dy) {
        double[] r = xy.clone();
        for (int i = 0; i < r.length; i += 2) {
            r[i] += dx;
            r[i + 1] += dy;
        }
        return new Spine(r);
    }

    /** Every coordinate multiplied by {@code factor} (e.g. µm per pixel). */
    public Spine scaled(double factor) {
        double[] r = new double[xy.length];
        for (int i = 0; i < r.length; i++) {
            r[i] = xy[i] * factor;
        }
        return new Spine(r);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Spine s && Arrays.equals(xy, s.xy);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(xy);
    }
}
