package org.wormsim.physics.planar;

import org.wormsim.model.BodyState;

/** The {@link BodyState} of a planar chain in user units (µm, rad), lying flat: points and centres at their radius above the agar. */
final class PlanarSnapshot {
    private static final double UM = 1e-6;

    private PlanarSnapshot() {
    }

    /**
     * @param q reduced coordinates (m, rad), bends from index 3
     * @param rate joint rates, rad/s
     * @param phi segment directions; cx, cy centres; ex, ey axes; jx, jy joint pivots; halfLen, radius: m
     */
    static BodyState of(double timeS, double[] q, double[] rate, double[] phi, double[] cx, double[] cy, double[] ex,
            double[] ey, double[] jx, double[] jy, double[] halfLen, double[] radius) {
        int n = phi.length;
        double[] pts = new double[3 * (n + 1)];
        pts[0] = (cx[0] - halfLen[0] * ex[0]) / UM;
        pts[1] = (cy[0] - halfLen[0] * ey[0]) / UM;
        pts[2] = radius[0] / UM;
        for (int k = 0; k < n - 1; k++) {
            pts[3 * k + 3] = jx[k] / UM;
            pts[3 * k + 4] = jy[k] / UM;
            pts[3 * k + 5] = (radius[k] + radius[k + 1]) / 2 / UM;
        }
        int t = n - 1;
        pts[3 * n] = (cx[t] + halfLen[t] * ex[t]) / UM;
        pts[3 * n + 1] = (cy[t] + halfLen[t] * ey[t]) / UM;
        pts[3 * n + 2] = radius[t] / UM;
        double[] poses = new double[7 * n];
        for (int i = 0; i < n; i++) {
            poses[7 * i] = cx[i] / UM;
            poses[7 * i + 1] = cy[i] / UM;
            poses[7 * i + 2] = radius[i] / UM;
            poses[7 * i + 3] = Math.cos(phi[i] / 2);
            poses[7 * i + 6] = Math.sin(phi[i] / 2);
        }
        double[] ang = new double[2 * (n - 1)];
        double[] rt = new double[2 * (n - 1)];
        for (int k = 0; k < n - 1; k++) {
            ang[2 * k] = q[3 + k];
            rt[2 * k] = rate[k];
        }
        return new BodyState(timeS, pts, poses, ang, rt);
    }
}
