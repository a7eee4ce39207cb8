package org.wormsim.model;

/**
 * A snapshot of the worm at one instant, in user units (µm, seconds, radians), independent of the
 * physics engine that produced it. The agar is the plane z = 0; z points up.
 */
public final class BodyState {
    private final double timeS;
    private final double[] pointsUm;
    private final double[] posesUm;
    private final double[] angles;
    private final double[] rates;

    /**
     * @param timeS simulated time, s ≥ 0
     * @param pointsUm (N+1)×3: head tip, the N−1 joints, tail tip; x, y, z in µm
     * @param segmentPoses N×7: centre x, y, z in µm, then the unit quaternion w, x, y, z that maps
     *     body axes (x along the body, head to tail; y across; z up when lying flat) to the world
     * @param jointAnglesRad (N−1)×2: D/V then L/R bend of each joint, rad
     * @param jointRatesRadPerS (N−1)×2: their rates, rad/s
     */
    public BodyState(double timeS, double[] pointsUm, double[] segmentPoses, double[] jointAnglesRad,
            double[] jointRatesRadPerS) {
        int n = segmentPoses.length / 7;
        if (pointsUm.length != 3 * (n + 1) || jointAnglesRad.length != 2 * (n - 1)
                || jointRatesRadPerS.length != jointAnglesRad.length) {
            throw new IllegalArgumentException("inconsistent body state arrays for " + n + " segments");
        }
        this.timeS = timeS;
        this.pointsUm = pointsUm.clone();
        this.posesUm = segmentPoses.clone();
        this.angles = jointAnglesRad.clone();
        this.rates = jointRatesRadPerS.clone();
    }

    public double timeS() {
        return timeS;
    }

    public int segmentCount() {
        return posesUm.length / 7;
    }

    public int jointCount() {
        return angles.length / 2;
    }

    /** Coordinate {@code axis} (0 = x, 1 = y, 2 = z) of skeleton point {@code i}, µm. */
    public double point(int i, int axis) {
        return pointsUm[3 * i + axis];
    }

    /** Component {@code c} (0–2 centre µm, 3–6 quaternion w, x, y, z) of segment {@code i}'s pose. */
    public double pose(int i, int c) {
        return posesUm[7 * i + c];
    }

    /** D/V bend of joint {@code k}, rad; positive is ventral. */
    public double dvAngle(int k) {
        return angles[2 * k];
    }

    /** L/R bend of joint {@code k}, rad. */
    public double lrAngle(int k) {
        return angles[2 * k + 1];
    }

    public double dvRate(int k) {
        return rates[2 * k];
    }

    public double lrRate(int k) {
        return rates[2 * k + 1];
    }

    /** Planar skeleton points, (N+1)×2, x then y in µm: the 3D points projected on the agar. */
    public double[] planarPointsUm() {
        int m = pointsUm.length / 3;
        double[] xy = new double[2 * m];
        for (int i = 0; i < m; i++) {
            xy[2 * i] = pointsUm[3 * i];
            xy[2 * i + 1] = pointsUm[3 * i + 1];
        }
        return xy;
    }
}
