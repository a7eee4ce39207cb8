package org.wormsim.features;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.skeleton.FrameStatus;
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

    /**
     * The features of {@code s}; frames without a skeleton give NaN features and are counted out
     * (coiled frames have one and are measured like ok ones).
     */
    public static ClipFeatures extract(SkeletonSeries s) {
        return extract(s, MotionThresholds.DEFAULT);
    }

    /** The features of {@code s}, its motion states judged by {@code motion}. */
    public static ClipFeatures extract(SkeletonSeries s, MotionThresholds motion) {
        return extract(s, motion, i -> true);
    }

    /**
     * The clip measured over its forward stretches only.
     *
     * @param features the features over the stretches' frames (frequency, wavelength, wave fit and
     *     duration are the stretches' own, weighted by duration); null when there is no stretch
     * @param stretches the forward events used
     * @param seconds their total duration, s
     */
    public record Stretches(ClipFeatures features, List<MotionEvent> stretches, double seconds) {
    }

    /**
     * {@code s} measured over its forward events of at least {@code minSeconds} each: per-frame
     * statistics over their frames together (frames outside count as frames without a skeleton, so
     * no derivative bridges two stretches), and the body wave of each stretch on its own — one
     * sinusoid does not fit two stretches with unrelated phases — averaged with the stretches'
     * durations as weights.
     */
    public static Stretches forwardStretches(SkeletonSeries s, MotionThresholds motion, double minSeconds) {
        ClipFeatures all = extract(s, motion);
        List<MotionEvent> used = all.events().stream()
                .filter(e -> e.state() == Motion.FORWARD && e.durationS() >= minSeconds - 1e-9).toList();
        if (used.isEmpty()) {
            return new Stretches(null, used, 0);
        }
        List<SkeletonFrame> in = s.frames();
        java.util.function.IntPredicate inAny = i -> used.stream()
                .anyMatch(e -> in.get(i).index() >= e.startFrame() && in.get(i).index() <= e.endFrame());
        double seconds = 0;
        double f = 0;
        double wl = 0;
        double fit = 0;
        double dir = 0;
        double wlWeight = 0;
        for (MotionEvent e : used) {
            ClipFeatures one = extract(s, motion, i -> in.get(i).index() >= e.startFrame() && in.get(i).index() <= e.endFrame());
            double w = e.durationS();
            seconds += w;
            f += w * one.frequencyHz();
            fit += w * one.waveFit();
            dir += w * one.waveDirection();
            if (Double.isFinite(one.wavelengthBodyLengths())) {
                wl += w * one.wavelengthBodyLengths();
                wlWeight += w;
            }
        }
        BodyWave.Result wave = new BodyWave.Result(f / seconds, wlWeight > 0 ? wl / wlWeight : Double.NaN,
                (int) Math.signum(dir), fit / seconds);
        return new Stretches(extract(s, motion, inAny).withWave(wave, seconds), used, seconds);
    }

    /**
     * The features of the frames of {@code s} that {@code include} accepts (by position in the
     * series); the others count as frames without a skeleton, so no derivative bridges them.
     */
    static ClipFeatures extract(SkeletonSeries s, MotionThresholds motion, java.util.function.IntPredicate include) {
        List<SkeletonFrame> in = s.frames();
        int n = in.size();
        boolean centroid = s.centroidOnly();
        int joints = Math.max(0, s.points() - 2);
        Posture[] post = new Posture[n];
        double[] t = new double[n];
        double[] cx = new double[n];
        double[] cy = new double[n];
        double[][] bend = new double[n][];
        double[] endToEnd = new double[n];
        double[][] bendByJoint = new double[joints][n];
        double[] jointPos = new double[joints];
        int okCount = 0;
        for (int i = 0; i < n; i++) {
            SkeletonFrame f = in.get(i);
            t[i] = f.timeS();
            boolean position = f.hasLine() && include.test(i);
            post[i] = position && !centroid ? Posture.of(f.spine()) : null;
            endToEnd[i] = post[i] == null ? Double.NaN
                    : Math.hypot(f.spine().x(f.spine().size() - 1) - f.spine().x(0),
                            f.spine().y(f.spine().size() - 1) - f.spine().y(0)) / post[i].length();
            cx[i] = centroid && position ? f.spine().x(0) : post[i] == null ? Double.NaN : post[i].cx();
            cy[i] = centroid && position ? f.spine().y(0) : post[i] == null ? Double.NaN : post[i].cy();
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
            if (p == null && centroid && Double.isFinite(cx[i])) {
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
        int[] index = new int[n];
        FrameStatus[] status = new FrameStatus[n];
        double[] ux = new double[n];
        double[] uy = new double[n];
        double[] len = new double[n];
        double centroidLength = s.unit() == LengthUnit.UM ? CENTROID_ONLY_LENGTH_UM : Double.NaN;
        for (int i = 0; i < n; i++) {
            index[i] = in.get(i).index();
            status[i] = include.test(i) ? in.get(i).status() : FrameStatus.NO_WORM;
            ux[i] = post[i] == null ? Double.NaN : post[i].ux();
            uy[i] = post[i] == null ? Double.NaN : post[i].uy();
            len[i] = centroid ? centroidLength : post[i] == null ? Double.NaN : post[i].length();
        }
        boolean camera = "image".equals(s.provenance().get("frame_of_reference"));
        MotionStates.Result states = MotionStates.classify(index, t, status, cx, cy, ux, uy, len, endToEnd, bendByJoint,
                angVel, BodyWave.selectJoints(jointPos), motion, camera);
        Map<String, String> missing = centroid ? centroidNotComputable(s.unit()) : Map.of();
        if (states.source() == MotionSource.BODY_WAVE) {
            out = out.stream().map(FrameFeatures::withoutVelocity).toList();
            missing = new LinkedHashMap<>(missing);
            for (String k : List.of("forward_velocity_" + s.unit().token() + "_per_s", "speed_" + s.unit().token() + "_per_s",
                    "distance_travelled_" + s.unit().token(), "net_displacement_" + s.unit().token())) {
                missing.put(k, "the camera follows the worm (motion from the body wave): its travel is unknown");
            }
        }
        return new ClipFeatures(s.unit(), joints, out, wave, pathLength(cx, cy), netDisplacement(t, cx, cy),
                duration(t, cx), jointPos, states.states(), states.events(), missing, states.source());
    }

    /**
     * What centroid-only data cannot give: everything of the centre line, and the motion states
     * that need a head (forward, backward) or a body (turn); in pixels, with no body length to
     * scale the thresholds, no motion state at all.
     */
    private static Map<String, String> centroidNotComputable(LengthUnit unit) {
        Map<String, String> missing = new LinkedHashMap<>();
        String u = unit.token();
        for (String k : List.of("forward_velocity_" + u + "_per_s", "amplitude_pct", "length_" + u, "bend_jKK_rad",
                "angvel_jKK_rad_per_s", "frequency_hz", "wavelength_body_lengths", "wave_direction", "wave_fit")) {
            missing.put(k, "centroid-only data: no centre line");
        }
        for (Motion m : List.of(Motion.FORWARD, Motion.BACKWARD, Motion.TURN)) {
            missing.put("motion_" + m.token() + "_fraction", "centroid-only data: no head or body to tell it");
            missing.put("motion_" + m.token() + "_events", "centroid-only data: no head or body to tell it");
        }
        if (unit != LengthUnit.UM) {
            for (String k : List.of("motion", "motion_paused_fraction", "motion_paused_events")) {
                missing.put(k, "centroid-only data in pixels: no body length to scale the motion thresholds");
            }
        }
        return missing;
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
