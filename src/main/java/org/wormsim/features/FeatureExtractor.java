package org.wormsim.features;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Measures a skeleton series, simulated or filmed, with one piece of code (docs/FEATURES.md):
 * per-frame {@link Posture} and its time derivatives ({@link TimeDerivative}), summary statistics
 * per clip ({@link Stats}), the body wave ({@link BodyWave}) and the motion state ({@link Motion}).
 * A centroid-only series (one point per frame) gives the features of the position alone (centroid,
 * velocity, speed, path, pauses) and names the others as not computable. Pure computation, no I/O.
 */
public final class FeatureExtractor {
    private FeatureExtractor() {
    }

    /**
     * Body length assumed for the motion thresholds of centroid-only data in µm, which has no
     * length of its own: 1000 µm, the model's body (docs/MODEL.md, Table 1).
     */
    public static final double CENTROID_ONLY_LENGTH_UM = 1000;

    /** The features of {@code s}; frames without a skeleton give NaN features and are counted out. */
    public static ClipFeatures extract(SkeletonSeries s) {
        List<SkeletonFrame> in = s.frames();
        int n = in.size();
        boolean centroid = s.centroidOnly();
        int joints = Math.max(0, s.points() - 2);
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
            post[i] = f.ok() && !centroid ? Posture.of(f.spine()) : null;
            cx[i] = centroid && f.ok() ? f.spine().x(0) : post[i] == null ? Double.NaN : post[i].cx();
            cy[i] = centroid && f.ok() ? f.spine().y(0) : post[i] == null ? Double.NaN : post[i].cy();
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
            if (p == null && centroid && f.ok()) {
                out.add(new FrameFeatures(f.index(), f.timeS(), f.status(), Double.NaN, cx[i], cy[i], vx[i], vy[i],
                        Math.hypot(vx[i], vy[i]), Double.NaN, Double.NaN, bend[i], w));
                continue;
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
        Map<String, String> missing = new LinkedHashMap<>();
        String u = s.unit().token();
        double length = centroid ? (s.unit() == LengthUnit.UM ? CENTROID_ONLY_LENGTH_UM : Double.NaN)
                : Stats.of(out.stream().mapToDouble(FrameFeatures::length).toArray()).median();
        if (centroid) {
            String why = "centroid-only data: no centre line";
            for (String k : List.of("forward_velocity_" + u + "_per_s", "amplitude_pct", "length_" + u, "bend_jKK_rad",
                    "angvel_jKK_rad_per_s", "frequency_hz", "wavelength_body_lengths", "wave_direction", "wave_fit",
                    "forward_fraction", "backward_fraction")) {
                missing.put(k, why);
            }
        }
        if (!Double.isFinite(length)) {
            for (String k : List.of("motion", "pause_count", "paused_fraction", "forward_fraction", "backward_fraction")) {
                missing.putIfAbsent(k, centroid ? "centroid-only data in pixels: no body length to scale the motion"
                        + " thresholds" : "no body length to scale the motion thresholds");
            }
        }
        double[] speed = out.stream().mapToDouble(FrameFeatures::speed).toArray();
        double[] fwd = out.stream().mapToDouble(FrameFeatures::forwardVelocity).toArray();
        Motion.Result motion = Double.isFinite(length) ? Motion.of(t, speed, fwd, length, !centroid)
                : new Motion.Result(new Motion.State[n], 0);
        Map<String, Double> motionValues = new LinkedHashMap<>();
        motionValues.put("pause_count", (double) motion.pauses());
        motionValues.put("paused_fraction", motion.fraction(Motion.State.PAUSED, speed));
        motionValues.put("forward_fraction", motion.fraction(Motion.State.FORWARD, speed));
        motionValues.put("backward_fraction", motion.fraction(Motion.State.BACKWARD, speed));
        return new ClipFeatures(s.unit(), joints, out, wave, pathLength(cx, cy), netDisplacement(t, cx, cy),
                duration(t, cx), jointPos, motion, motionValues, missing);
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
