package org.wormsim.render;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * A body state built from D/V joint angles alone: the worm lying flat on the agar, centroid at
 * (x, 0), mean heading along +x. Kinematic geometry, not physics: used to pose the worm for
 * benchmarks and by test doubles.
 */
final class FlatPose {
    private FlatPose() {
    }

    /**
     * @param dvAngles one D/V bend per joint, rad
     * @param dvRates their rates, rad/s
     * @param centroidXUm x of the skeleton points' centroid, µm
     */
    static BodyState of(Body body, double timeS, double[] dvAngles, double[] dvRates, double centroidXUm) {
        int n = body.segmentCount();
        double[] heading = new double[n];
        for (int k = 0; k < n - 1; k++) {
            heading[k + 1] = heading[k] + dvAngles[k];
        }
        double mean = 0;
        for (double h : heading) {
            mean += h / n;
        }
        double[] pts = new double[3 * (n + 1)];
        for (int i = 0; i < n; i++) {
            heading[i] -= mean;
            pts[3 * (i + 1)] = pts[3 * i] + body.segment(i).lengthUm() * Math.cos(heading[i]);
            pts[3 * (i + 1) + 1] = pts[3 * i + 1] + body.segment(i).lengthUm() * Math.sin(heading[i]);
        }
        double cx = 0;
        double cy = 0;
        for (int i = 0; i <= n; i++) {
            cx += pts[3 * i] / (n + 1);
            cy += pts[3 * i + 1] / (n + 1);
        }
        for (int i = 0; i <= n; i++) {
            pts[3 * i] += centroidXUm - cx;
            pts[3 * i + 1] -= cy;
            pts[3 * i + 2] = body.segment(Math.min(i, n - 1)).radiusUm();
        }
        double[] poses = new double[7 * n];
        for (int i = 0; i < n; i++) {
            poses[7 * i] = (pts[3 * i] + pts[3 * i + 3]) / 2;
            poses[7 * i + 1] = (pts[3 * i + 1] + pts[3 * i + 4]) / 2;
            poses[7 * i + 2] = body.segment(i).radiusUm();
            poses[7 * i + 3] = Math.cos(heading[i] / 2);
            poses[7 * i + 6] = Math.sin(heading[i] / 2);
        }
        double[] a2 = new double[2 * (n - 1)];
        double[] r2 = new double[2 * (n - 1)];
        for (int k = 0; k < n - 1; k++) {
            a2[2 * k] = dvAngles[k];
            r2[2 * k] = dvRates[k];
        }
        return new BodyState(timeS, pts, poses, a2, r2);
    }

    /** A travelling sine bend of {@code amplitudeRad}, wavelength 0.65 body, 0.3 Hz, at time t. */
    static BodyState wave(Body body, double timeS, double amplitudeRad, double centroidXUm) {
        int j = body.jointCount();
        double[] a = new double[j];
        double[] r = new double[j];
        for (int k = 0; k < j; k++) {
            double phase = 2 * Math.PI * (body.jointPositionUm(k) / body.lengthUm() / 0.65 - 0.3 * timeS);
            a[k] = amplitudeRad * Math.sin(phase);
            r[k] = -2 * Math.PI * 0.3 * amplitudeRad * Math.cos(phase);
        }
        return of(body, timeS, a, r, centroidXUm);
    }
}
