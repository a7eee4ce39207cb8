package org.wormsim.analyzer;

import org.wormsim.skeleton.Spine;

/** Distance from a point to a centre line, for the tests that compare centre lines with references. */
public final class PathDistance {
    private PathDistance() {
    }

    /** {distance from (px, py) to the polyline {@code s}, arc length along it of the nearest point}. */
    public static double[] nearest(double px, double py, Spine s) {
        double best = Double.POSITIVE_INFINITY;
        double at = 0;
        double arc = 0;
        for (int j = 0; j + 1 < s.size(); j++) {
            double ax = s.x(j);
            double ay = s.y(j);
            double dx = s.x(j + 1) - ax;
            double dy = s.y(j + 1) - ay;
            double l2 = dx * dx + dy * dy;
            double t = l2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2));
            double dist = Math.hypot(px - ax - t * dx, py - ay - t * dy);
            if (dist < best) {
                best = dist;
                at = arc + t * Math.sqrt(l2);
            }
            arc += Math.sqrt(l2);
        }
        return new double[] {best, at};
    }
}
