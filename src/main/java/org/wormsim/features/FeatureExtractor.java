package org.wormsim.features;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Measures a skeleton series, simulated or filmed, with one piece of code (docs/FEATURES.md):
 * per-frame {@link Posture} and its time derivatives ({@link TimeDerivative}), summary statistics
 * per clip ({@link Stats}), and the body wave ({@link BodyWave}). Pure computation, no I/O.
 */
public final class FeatureExtractor {
    private FeatureExtractor() {
    }

    /** The features of {@code s}; frames without a skeleton give NaN features and are counted out. */
    public static ClipFeatures extract(SkeletonSeries s) {
        List<SkeletonFrame> in = s.frames();
        int n = in.size();
        int joints = s.points() - 2;
        Posture[] post = new Posture[n];
        double[] t = new double[n];
        double[] cx = new double[n];
        double[] cy = new double[n];
        double[][] bend = new double[n][];
        double[][] bendByJoint = new double[joints][n];
        double[] jointPos = new double[joints];
        int okCount = 0;
        for (int i = 0; i < n; i++) {
            SkeletonFrame f = in.get(i);
            t[i] = f.timeS();
            post[i] = f.ok() ? Posture.of(f.spine()) : null;
            cx[i] = post[i] == null ? Double.NaN : post[i].cx();
            cy[i] = post[i] == null ? Double.NaN : post[i].cy();
            bend[i] = post[i] == null ? nan(joints) : post[i].bendRad();
            for (int j = 0; j < joints; j++) {
                bendByJoint[j][i] = bend[i][j];
            }
            if (post[i] != null && post[i].length() > 0) {
                addJointPositions(f.spine(), jointPos);
                okCount++;
            }
        }
        for (int j = 0; j < joints; j++) {
            jointPos[j] = okCount > 0 ? jointPos[j] / okCount : (j + 1.0) / (joints + 1);
        }
        double[] vx = TimeDerivative.of(t, cx, false);
        double[] vy = TimeDerivative.of(t, cy, false);
        double[][] angVel = new double[joints][];
        for (int j = 0; j < joints; j++) {
            angVel[j] = TimeDerivative.of(t, bendByJoint[j], true);
        }
        List<FrameFeatures> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            SkeletonFrame f = in.get(i);
            Posture p = post[i];
            double[] w = new double[joints];
            for (int j = 0; j < joints; j++) {
                w[j] = angVel[j][i];
            }
            if (p == null) {
                out.add(new FrameFeatures(f.index(), f.timeS(), f.status(), Double.NaN, Double.NaN, Double.NaN,
                        Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, bend[i], w));
                continue;
            }
            double speed = Math.hypot(vx[i], vy[i]);
            double fwd = vx[i] * p.ux() + vy[i] * p.uy();
            out.add(new FrameFeatures(f.index(), f.timeS(), f.status(), p.length(), p.cx(), p.cy(), vx[i], vy[i],
                    speed, fwd, p.amplitudePercent(), bend[i], w));
        }
        BodyWave.Result wave = BodyWave.of(t, bend, jointPos);
        return new ClipFeatures(s.unit(), joints, out, wave, pathLength(cx, cy), netDisplacement(t, cx, cy),
                duration(t, cx), jointPos);
    }

    /**
     * Adds, per joint k, the fractional arc position of the centre of the bend it measures: the
     * mean of the midpoints of its two segments, (s_{k−1} + 2 s_k + s_{k+1}) / 4.
     */
    private static void addJointPositions(Spine sp, double[] acc) {
        int n = sp.size();
        double[] s = new double[n];
        for (int k = 1; k < n; k++) {
            s[k] = s[k - 1] + Math.hypot(sp.x(k) - sp.x(k - 1), sp.y(k) - sp.y(k - 1));
        }
        double len = s[n - 1];
        for (int k = 1; k + 1 < n; k++) {
            acc[k - 1] += (s[k - 1] + 2 * s[k] + s[k + 1]) / (4 * len);
        }
    }

    private static double pathLength(double[] x, double[] y) {
        double d = 0;
        for (int i = 1; i < x.length; i++) {
            double step = Math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
            if (Double.isFinite(step)) {
                d += step;
            }
        }
        return d;
    }

    private static double netDisplacement(double[] t, double[] x, double[] y) {
        int a = first(x);
        int b = last(x);
        return a < 0 ? Double.NaN : Math.hypot(x[b] - x[a], y[b] - y[a]);
    }

    private static double duration(double[] t, double[] x) {
        int a = first(x);
        return a < 0 ? Double.NaN : t[last(x)] - t[a];
    }

    private static int first(double[] x) {
        for (int i = 0; i < x.length; i++) {
            if (Double.isFinite(x[i])) {
                return i;
            }
        }
        return -1;
    }

    private static int last(double[] x) {
        for (int i = x.length - 1; i >= 0; i--) {
            if (Double.isFinite(x[i])) {
                return i;
            }
        }
        return -1;
    }

    private static double[] nan(int n) {
        double[] a = new double[n];
        java.util.Arrays.fill(a, Double.NaN);
        return a;
    }
}
