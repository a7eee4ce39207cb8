package org.wormsim.microscope;

import org.wormsim.model.BodyState;

/**
 * A rigid motion of the agar plane: a rotation by {@code angleRad} about the world z axis through
 * the origin, then a translation by ({@code dxUm}, {@code dyUm}). Applied to a {@link BodyState} it
 * moves every skeleton point and segment centre and turns every segment's orientation (the
 * rotation's quaternion times the segment's); heights, joint angles and their rates, all
 * relative to the body, are unchanged. Places a simulated worm on a plate ({@link PlateLayout}).
 *
 * @param angleRad rotation about +z (counter-clockwise seen from above), rad, finite
 * @param dxUm translation along x after the rotation, µm, finite
 * @param dyUm translation along y after the rotation, µm, finite
 */
public record RigidMotion(double angleRad, double dxUm, double dyUm) {
    public RigidMotion {
        if (!Double.isFinite(angleRad) || !Double.isFinite(dxUm) || !Double.isFinite(dyUm)) {
            throw new IllegalArgumentException("a rigid motion needs a finite angle and shift, got " + angleRad
                    + " rad, (" + dxUm + ", " + dyUm + ") µm");
        }
    }

    /** The motion that turns by {@code angleRad} about the point (xUm, yUm) and then moves that point to (toXUm, toYUm). */
    public static RigidMotion turnAbout(double angleRad, double xUm, double yUm, double toXUm, double toYUm) {
        double c = Math.cos(angleRad);
        double s = Math.sin(angleRad);
        return new RigidMotion(angleRad, toXUm - (c * xUm - s * yUm), toYUm - (s * xUm + c * yUm));
    }

    /** World x of the point (xUm, yUm) after the motion, µm. */
    public double x(double xUm, double yUm) {
        return Math.cos(angleRad) * xUm - Math.sin(angleRad) * yUm + dxUm;
    }

    /** World y of the point (xUm, yUm) after the motion, µm. */
    public double y(double xUm, double yUm) {
        return Math.sin(angleRad) * xUm + Math.cos(angleRad) * yUm + dyUm;
    }

    /** {@code s} moved rigidly, at its own time. */
    public BodyState apply(BodyState s) {
        return apply(s, s.timeS());
    }

    /** {@code s} moved rigidly, at time {@code timeS}. */
    public BodyState apply(BodyState s, double timeS) {
        double c = Math.cos(angleRad);
        double sn = Math.sin(angleRad);
        int n = s.segmentCount();
        double[] pts = new double[3 * (n + 1)];
        for (int i = 0; i <= n; i++) {
            double x = s.point(i, 0);
            double y = s.point(i, 1);
            pts[3 * i] = c * x - sn * y + dxUm;
            pts[3 * i + 1] = sn * x + c * y + dyUm;
            pts[3 * i + 2] = s.point(i, 2);
        }
        // the rotation's quaternion (cos a/2, 0, 0, sin a/2) times each segment's (w, x, y, z)
        double qc = Math.cos(angleRad / 2);
        double qs = Math.sin(angleRad / 2);
        double[] poses = new double[7 * n];
        for (int i = 0; i < n; i++) {
            double x = s.pose(i, 0);
            double y = s.pose(i, 1);
            double w = s.pose(i, 3);
            double qx = s.pose(i, 4);
            double qy = s.pose(i, 5);
            double qz = s.pose(i, 6);
            poses[7 * i] = c * x - sn * y + dxUm;
            poses[7 * i + 1] = sn * x + c * y + dyUm;
            poses[7 * i + 2] = s.pose(i, 2);
            poses[7 * i + 3] = qc * w - qs * qz;
            poses[7 * i + 4] = qc * qx - qs * qy;
            poses[7 * i + 5] = qc * qy + qs * qx;
            poses[7 * i + 6] = qc * qz + qs * w;
        }
        int j = s.jointCount();
        double[] angles = new double[2 * j];
        double[] rates = new double[2 * j];
        for (int k = 0; k < j; k++) {
            angles[2 * k] = s.dvAngle(k);
            angles[2 * k + 1] = s.lrAngle(k);
            rates[2 * k] = s.dvRate(k);
            rates[2 * k + 1] = s.lrRate(k);
        }
        return new BodyState(timeS, pts, poses, angles, rates);
    }
}
