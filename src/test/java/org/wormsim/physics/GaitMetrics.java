package org.wormsim.physics;

import org.wormsim.model.BodyState;

/**
 * Gait measures of a run, accumulated frame by frame from {@link BodyState} snapshots (used by
 * {@link OdeWormProbe} and the locomotion tests). Definitions (docs/PHYSICS.md, "Measurements"):
 * <ul>
 * <li>centroid: arc-length centroid of the 26-point skeleton in the plane (segment midpoints
 * weighted by segment length);</li>
 * <li>forward speed: centroid displacement between consecutive frames divided by the frame
 * interval, projected on the head direction (the skeleton's principal axis oriented toward the
 * head tip), averaged over frames;</li>
 * <li>amplitude: width of the 26 points across their principal axis divided by the body length,
 * %, averaged over frames;</li>
 * <li>mean |θ_dv| per joint over frames;</li>
 * <li>frequency: upward zero crossings of θ_dv at the middle joint, (n − 1)/(t_last − t_first).</li>
 * </ul>
 */
final class GaitMetrics {
    private final double lengthUm;
    private final int freqJoint;
    private double[] prevCentroid;
    private double prevTime;
    private double[] prevDir;
    private double speedSum;
    private int speedCount;
    private double ampSum;
    private int frames;
    private double[] bendSum;
    private double prevAngle = Double.NaN;
    private double firstCross = Double.NaN;
    private double lastCross = Double.NaN;
    private int crossings;
    private double[] firstCentroid;
    private double firstTime;

    GaitMetrics(double lengthUm, int joints) {
        this.lengthUm = lengthUm;
        this.bendSum = new double[joints];
        this.freqJoint = joints / 2;
    }

    void add(BodyState s) {
        int m = s.segmentCount() + 1;
        double cx = 0;
        double cy = 0;
        double total = 0;
        for (int i = 0; i < m - 1; i++) {
            double dx = s.point(i + 1, 0) - s.point(i, 0);
            double dy = s.point(i + 1, 1) - s.point(i, 1);
            double l = Math.hypot(dx, dy);
            cx += l * 0.5 * (s.point(i, 0) + s.point(i + 1, 0));
            cy += l * 0.5 * (s.point(i, 1) + s.point(i + 1, 1));
            total += l;
        }
        cx /= total;
        cy /= total;
        double sxx = 0;
        double sxy = 0;
        double syy = 0;
        for (int i = 0; i < m; i++) {
            double dx = s.point(i, 0) - cx;
            double dy = s.point(i, 1) - cy;
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
        }
        double ang = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double ux = Math.cos(ang);
        double uy = Math.sin(ang);
        if ((s.point(0, 0) - cx) * ux + (s.point(0, 1) - cy) * uy < 0) {
            ux = -ux;
            uy = -uy;
        }
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < m; i++) {
            double w = -(s.point(i, 0) - cx) * uy + (s.point(i, 1) - cy) * ux;
            lo = Math.min(lo, w);
            hi = Math.max(hi, w);
        }
        ampSum += 100 * (hi - lo) / lengthUm;
        frames++;
        for (int k = 0; k < bendSum.length; k++) {
            bendSum[k] += Math.abs(s.dvAngle(k));
        }
        double t = s.timeS();
        if (prevCentroid != null) {
            double dt = t - prevTime;
            double vx = (cx - prevCentroid[0]) / dt;
            double vy = (cy - prevCentroid[1]) / dt;
            double hx = ux + prevDir[0];
            double hy = uy + prevDir[1];
            double hn = Math.hypot(hx, hy);
            speedSum += (vx * hx + vy * hy) / hn;
            speedCount++;
        } else {
            firstCentroid = new double[] {cx, cy};
            firstTime = t;
        }
        prevCentroid = new double[] {cx, cy};
        prevDir = new double[] {ux, uy};
        prevTime = t;
        double a = s.dvAngle(freqJoint);
        if (prevAngle < 0 && a >= 0) {
            crossings++;
            if (Double.isNaN(firstCross)) {
                firstCross = t;
            }
            lastCross = t;
        }
        prevAngle = a;
    }

    /** Mean forward centroid speed, µm/s. */
    double forwardSpeed() {
        return speedSum / speedCount;
    }

    /** Net centroid displacement divided by elapsed time, µm/s (heading wander lowers it). */
    double netSpeed() {
        return Math.hypot(prevCentroid[0] - firstCentroid[0], prevCentroid[1] - firstCentroid[1]) / (prevTime - firstTime);
    }

    /** Mean amplitude, % of body length. */
    double amplitude() {
        return ampSum / frames;
    }

    /** Mean |θ_dv| of joint k, rad. */
    double meanBend(int k) {
        return bendSum[k] / frames;
    }

    int joints() {
        return bendSum.length;
    }

    /** Body-wave frequency at the middle joint, Hz (NaN with fewer than 2 crossings). */
    double frequency() {
        return crossings < 2 ? Double.NaN : (crossings - 1) / (lastCross - firstCross);
    }
}
