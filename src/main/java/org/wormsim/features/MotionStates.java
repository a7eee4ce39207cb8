package org.wormsim.features;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.wormsim.skeleton.FrameStatus;

/**
 * Labels every frame forward, backward, paused, turn or unknown, and cuts the clip into events
 * (docs/FEATURES.md, "Motion states"), after the Worm Tracker 2 definitions (Yemini et al. 2013),
 * in body lengths so that pixels and micrometres are judged alike:
 * <ol>
 * <li>velocity: the centroid's displacement over {@code velocityWindowS} centred on the frame
 * (never bridging a frame without a skeleton; where the window is cut short by a gap or the clip's
 * end, at least 0.4 of it), projected on the frame's head direction, over the clip's median length:
 * &gt; 0 moving toward the head; where a frame has a position but no head direction (centroid-only
 * data) its speed instead, and it can be paused or unknown only;</li>
 * <li>wave direction: for neighbouring mid-body joints, θ_j ω_{j+1} − θ_{j+1} ω_j is
 * ω sin(kΔs) &gt; 0 for a wave θ = cos(ωt − ks) running head → tail; its sum over the joint pairs,
 * averaged over {@code waveWindowS} and divided by the sum of the magnitudes of its terms, is a
 * score in [−1, 1];</li>
 * <li>a frame is a turn when the analyzer found the body touching or folding onto itself
 * ({@code loop}, {@code too_short}, and the pose fit's {@code coiled} and {@code unresolved}) or its
 * head-to-tail distance is below {@code turnEndToEnd} of its length; paused at |v| ≤ the pause speed; forward at v ≥ the move speed unless the wave runs
 * clearly tail → head (score &lt; −{@code waveAgreement}), backward likewise; otherwise unknown;</li>
 * <li>forward, backward and paused stretches interrupted for at most {@code maxGapS} (not by a turn)
 * are joined; those shorter than {@code minEventS}, and forward or backward ones covering less than
 * {@code minDistanceBodyLengths}, become unknown. Turns are kept frame for frame.</li>
 * </ol>
 * A clip in the camera's frame whose centroid does not follow its travelling wave ({@link #pinned}:
 * the camera follows the worm, and no stage motion or stage log gave the plate's frame) has its
 * states read from the wave instead ({@link MotionSource#BODY_WAVE}): forward or backward by the
 * wave's direction (score beyond ±{@code waveAgreement}), paused only where the wave does not travel
 * and the mid-body joints turn slower than {@value #STILL_RAD_PER_S} rad/s on average, the speed
 * and the distance criterion unknown. A travelling wave is so never paused.
 * Pure computation over arrays; written by hand (no library implements these definitions).
 */
final class MotionStates {
    /** Mean |angular velocity| of the mid-body joints below which a body whose wave does not travel is still, rad/s. */
    static final double STILL_RAD_PER_S = 0.1;

    /**
     * Per-frame states, the events, what they were read from, and the per-frame velocity (body
     * lengths/s; NaN throughout when read from the body wave) and wave score.
     */
    record Result(Motion[] states, List<MotionEvent> events, MotionSource source, double[] velocity, double[] waveScore) {
    }

    private MotionStates() {
    }

    /**
     * @param bendByJoint bend angle per joint and frame
     * @param angVel angular velocity per joint and frame
     * @param mid joints (0-based, increasing) taken as the mid-body for the wave's direction
     */
    static Result classify(int[] index, double[] t, FrameStatus[] status, double[] cx, double[] cy, double[] ux,
            double[] uy, double[] length, double[] endToEnd, double[][] bendByJoint, double[][] angVel, int[] mid,
            MotionThresholds th, boolean cameraFrame) {
        int n = t.length;
        double len = median(length);
        double[] v = velocity(t, cx, cy, ux, uy, len, th.velocityWindowS());
        double[] wave = waveScore(t, bendByJoint, angVel, mid, th.waveWindowS());
        MotionSource source = cameraFrame && pinned(status, v, wave, th) ? MotionSource.BODY_WAVE : MotionSource.CENTROID;
        Motion[] s = new Motion[n];
        for (int i = 0; i < n; i++) {
            boolean folded = status[i] == FrameStatus.LOOP || status[i] == FrameStatus.TOO_SHORT
                    || status[i] == FrameStatus.COILED || status[i] == FrameStatus.UNRESOLVED;
            if (folded || status[i].hasLine() && endToEnd[i] < th.turnEndToEnd()) {
                s[i] = Motion.TURN;
            } else if (source == MotionSource.BODY_WAVE) {
                s[i] = fromWave(status[i], wave[i], stillness(angVel, mid, i), th);
            } else if (!status[i].hasLine() || !Double.isFinite(v[i])) {
                s[i] = Motion.UNKNOWN;
            } else if (Math.abs(v[i]) <= th.pauseBodyLengthsPerS()) {
                s[i] = Motion.PAUSED;
            } else if (!Double.isFinite(ux[i])) {
                s[i] = Motion.UNKNOWN;
            } else if (v[i] >= th.moveBodyLengthsPerS() && !(wave[i] < -th.waveAgreement())) {
                s[i] = Motion.FORWARD;
            } else if (v[i] <= -th.moveBodyLengthsPerS() && !(wave[i] > th.waveAgreement())) {
                s[i] = Motion.BACKWARD;
            } else {
                s[i] = Motion.UNKNOWN;
            }
        }
        double frame = frameInterval(t);
        if (source == MotionSource.BODY_WAVE) {
            Arrays.fill(v, Double.NaN);
        }
        bridge(s, t, th.maxGapS());
        prune(s, t, v, frame, th, source);
        return new Result(s, events(s, index, t, frame), source, v, wave);
    }

    /**
     * Whether the centroid fails to follow the wave: of the frames with a line whose wave runs
     * clearly one way (|score| &gt; {@code waveAgreement}), fewer than half move at crawling speed
     * (at least {@code moveBodyLengthsPerS}) the way the wave drives them. On the agar a travelling
     * wave carries the body along it (head → tail forward), so a centroid that does not follow is
     * one the camera follows.
     */
    private static boolean pinned(FrameStatus[] status, double[] v, double[] wave, MotionThresholds th) {
        int travelling = 0;
        int following = 0;
        for (int i = 0; i < v.length; i++) {
            if (status[i].hasLine() && Math.abs(wave[i]) > th.waveAgreement()) {
                travelling++;
                if (Math.signum(wave[i]) * v[i] >= th.moveBodyLengthsPerS()) {
                    following++;
                }
            }
        }
        return travelling >= 2 && 2 * following < travelling;
    }

    /** A frame's state from its wave alone: forward or backward by the wave's direction, paused when the body is still. */
    private static Motion fromWave(FrameStatus status, double wave, double stillness, MotionThresholds th) {
        if (!status.hasLine()) {
            return Motion.UNKNOWN;
        }
        if (wave > th.waveAgreement()) {
            return Motion.FORWARD;
        }
        if (wave < -th.waveAgreement()) {
            return Motion.BACKWARD;
        }
        return stillness < STILL_RAD_PER_S ? Motion.PAUSED : Motion.UNKNOWN;
    }

    /** Mean |angular velocity| of the mid-body joints at frame {@code i}, rad/s (NaN when none is finite). */
    private static double stillness(double[][] angVel, int[] mid, int i) {
        double sum = 0;
        int count = 0;
        for (int j : mid) {
            if (Double.isFinite(angVel[j][i])) {
                sum += Math.abs(angVel[j][i]);
                count++;
            }
        }
        return count == 0 ? Double.NaN : sum / count;
    }

    /** Joins runs of a moving or paused state interrupted for at most {@code maxGap} s, not by a turn. */
    private static void bridge(Motion[] s, double[] t, double maxGap) {
        int n = s.length;
        int i = 0;
        while (i < n) {
            Motion m = s[i];
            int end = i;
            while (end + 1 < n && s[end + 1] == m) {
                end++;
            }
            if (m == Motion.FORWARD || m == Motion.BACKWARD || m == Motion.PAUSED) {
                int j = end + 1;
                while (j < n && s[j] != m && s[j] != Motion.TURN && t[j] - t[end] <= maxGap + 1e-9) {
                    j++;
                }
                if (j < n && s[j] == m && j > end + 1 && t[j] - t[end] <= maxGap + 1e-9) {
                    Arrays.fill(s, end + 1, j, m);
                    continue;
                }
            }
            i = end + 1;
        }
    }

    /**
     * Too short moving and paused runs become unknown, and moving ones that travelled too little when
     * the travel is known (not from the body wave).
     */
    private static void prune(Motion[] s, double[] t, double[] v, double frame, MotionThresholds th, MotionSource source) {
        int n = s.length;
        int i = 0;
        while (i < n) {
            int end = i;
            while (end + 1 < n && s[end + 1] == s[i]) {
                end++;
            }
            Motion m = s[i];
            if (m == Motion.FORWARD || m == Motion.BACKWARD || m == Motion.PAUSED) {
                double duration = t[end] - t[i] + frame;
                double distance = 0;
                for (int k = i; k <= end; k++) {
                    if (Double.isFinite(v[k])) {
                        distance += v[k] * (k < end ? t[k + 1] - t[k] : frame);
                    }
                }
                boolean moving = m != Motion.PAUSED && source == MotionSource.CENTROID;
                if (duration < th.minEventS() - 1e-9 || moving && Math.abs(distance) < th.minDistanceBodyLengths()) {
                    Arrays.fill(s, i, end + 1, Motion.UNKNOWN);
                }
            }
            i = end + 1;
        }
    }

    private static List<MotionEvent> events(Motion[] s, int[] index, double[] t, double frame) {
        List<MotionEvent> out = new ArrayList<>();
        int i = 0;
        while (i < s.length) {
            int end = i;
            while (end + 1 < s.length && s[end + 1] == s[i]) {
                end++;
            }
            if (s[i] != Motion.UNKNOWN) {
                out.add(new MotionEvent(s[i], index[i], index[end], t[i], t[end] + frame));
            }
            i = end + 1;
        }
        return out;
    }

    /**
     * Forward velocity over a centred window, body lengths/s (the speed where the frame has no head
     * direction); NaN where the window has no span.
     */
    static double[] velocity(double[] t, double[] cx, double[] cy, double[] ux, double[] uy, double len, double window) {
        int n = t.length;
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = Double.NaN;
            if (!Double.isFinite(cx[i]) || !(len > 0)) {
                continue;
            }
            int a = i;
            while (a > 0 && Double.isFinite(cx[a - 1]) && t[i] - t[a - 1] <= window / 2 + 1e-9) {
                a--;
            }
            int b = i;
            while (b + 1 < n && Double.isFinite(cx[b + 1]) && t[b + 1] - t[i] <= window / 2 + 1e-9) {
                b++;
            }
            double span = t[b] - t[a];
            if (b > a && span >= 0.4 * window - 1e-9) {
                double dx = cx[b] - cx[a];
                double dy = cy[b] - cy[a];
                v[i] = (Double.isFinite(ux[i]) ? dx * ux[i] + dy * uy[i] : Math.hypot(dx, dy)) / span / len;
            }
        }
        return v;
    }

    /** The wave-direction score in [−1, 1] per frame (class comment); NaN where there is no wave. */
    static double[] waveScore(double[] t, double[][] bend, double[][] angVel, int[] mid, double window) {
        int n = t.length;
        double[] num = new double[n];
        double[] den = new double[n];
        for (int i = 0; i < n; i++) {
            for (int q = 0; q + 1 < mid.length; q++) {
                double a = bend[mid[q]][i];
                double b = bend[mid[q + 1]][i];
                double wa = angVel[mid[q]][i];
                double wb = angVel[mid[q + 1]][i];
                double x = a * wb;
                double y = b * wa;
                if (Double.isFinite(x) && Double.isFinite(y)) {
                    num[i] += x - y;
                    den[i] += Math.abs(x) + Math.abs(y);
                }
            }
        }
        double[] score = new double[n];
        for (int i = 0; i < n; i++) {
            double sn = 0;
            double sd = 0;
            for (int j = i; j >= 0 && t[i] - t[j] <= window / 2 + 1e-9; j--) {
                sn += num[j];
                sd += den[j];
            }
            for (int j = i + 1; j < n && t[j] - t[i] <= window / 2 + 1e-9; j++) {
                sn += num[j];
                sd += den[j];
            }
            score[i] = sd > 0 ? sn / sd : Double.NaN;
        }
        return score;
    }

    private static double frameInterval(double[] t) {
        if (t.length < 2) {
            return 0;
        }
        double[] d = new double[t.length - 1];
        for (int i = 1; i < t.length; i++) {
            d[i - 1] = t[i] - t[i - 1];
        }
        return median(d);
    }

    /** Median of the finite entries, NaN when there are none. */
    private static double median(double[] x) {
        return Stats.of(x).median();
    }
}
