package org.wormsim.microscope;

import org.wormsim.control.BendTrack;
import org.wormsim.io.Kymogram;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Environment;

/**
 * A measured worm's postures played by the model's body: each kymogram row becomes one frame's
 * {@link BodyState}, lying flat on the agar, in place of a simulation.
 *
 * <p>Shape: the kymogram's angles, scaled by the gain, turn N + 1 equal segments, resampled onto
 * the model's segments by heading interpolation ({@link BendTrack#resample}); its centre line is
 * built from them with its own segment lengths.
 *
 * <p>Motion: frame 0 has its centroid at the origin and its mean heading along +x; each later
 * frame is placed after the one before by {@link DragStep}, the rigid motion under which the
 * agar's drag on the body sums to zero force and torque (resistive-force theory, no inertia),
 * with the drag anisotropy of the configured medium ({@link #dragAnisotropy}). The body crawls
 * when that anisotropy exceeds 1 and stays put, net, when it is 1. Joint rates are finite
 * differences between frames.
 */
public final class PostureMotion {
    /** Largest {@code --posture-gain}: 4 turns a strong 0.8 rad bend into more than π. */
    public static final double MAX_GAIN = 4;
    /** Largest drag anisotropy used (Coulomb friction with a near-zero axial coefficient). */
    static final double MAX_ANISOTROPY = 1000;

    private PostureMotion() {
    }

    /**
     * The configured medium's drag across the body over the drag along it: c_lat / c_ax of the
     * agar film or the fluid, or μ_lat / μ_ax of Coulomb friction taken as a drag, at most
     * {@value #MAX_ANISOTROPY}.
     */
    public static double dragAnisotropy(Environment env, Body body) {
        double r = env.viscousDrag() ? env.lateralDragNsPerM2(body) / env.axialDragNsPerM2(body)
                : env.law() == AgarLaw.COULOMB ? env.friction().lateral() / env.friction().axial() : 1;
        return Double.isNaN(r) ? 1 : Math.min(r, MAX_ANISOTROPY);
    }

    /**
     * The body states of every row of {@code postures}, frame k at time k / {@code fps}.
     *
     * @param gain factor on every angle, in [0, {@value #MAX_GAIN}]
     * @param anisotropy drag across over drag along the body, &gt; 0 (1: no net motion)
     */
    public static List<BodyState> states(Kymogram postures, Body body, double gain, double fps, double anisotropy) {
        if (!(gain >= 0 && gain <= MAX_GAIN) || !(fps > 0)) {
            throw new IllegalArgumentException("need gain in [0, " + MAX_GAIN + "] and fps > 0, got " + gain + ", " + fps);
        }
        int n = body.segmentCount();
        double[] lengths = new double[n];
        for (int i = 0; i < n; i++) {
            lengths[i] = body.segment(i).lengthUm();
        }
        DragStep step = new DragStep(lengths, Math.max(anisotropy, 1 / MAX_ANISOTROPY));
        List<BodyState> out = new ArrayList<>(postures.frameCount());
        DragStep.Placement prev = null;
        double[] prevAngles = null;
        for (int k = 0; k < postures.frameCount(); k++) {
            double[] raw = postures.angles(k);
            for (int j = 0; j < raw.length; j++) {
                raw[j] *= gain;
            }
            double[] a = BendTrack.resample(raw, body);
            double[] heading = new double[n];
            for (int i = 1; i < n; i++) {
                heading[i] = heading[i - 1] + a[i - 1];
            }
            DragStep.Placement p = step.place(heading, prev);
            double[] rates = new double[n - 1];
            if (prevAngles != null) {
                for (int j = 0; j < n - 1; j++) {
                    rates[j] = (a[j] - prevAngles[j]) * fps;
                }
            }
            out.add(state(body, k / fps, p, a, rates));
            prev = p;
            prevAngles = a;
        }
        return out;
    }

    /** The flat body state of placement {@code p}: points and segment centres at their radius above the agar. */
    private static BodyState state(Body body, double timeS, DragStep.Placement p, double[] angles, double[] rates) {
        int n = body.segmentCount();
        double[] pts = new double[3 * (n + 1)];
        for (int i = 0; i <= n; i++) {
            pts[3 * i] = p.x(i);
            pts[3 * i + 1] = p.y(i);
            double r0 = body.segment(Math.max(i - 1, 0)).radiusUm();
            double r1 = body.segment(Math.min(i, n - 1)).radiusUm();
            pts[3 * i + 2] = i == 0 ? r1 : i == n ? r0 : (r0 + r1) / 2;
        }
        double[] poses = new double[7 * n];
        for (int i = 0; i < n; i++) {
            poses[7 * i] = p.midX(i);
            poses[7 * i + 1] = p.midY(i);
            poses[7 * i + 2] = body.segment(i).radiusUm();
            poses[7 * i + 3] = Math.cos(p.headingRad(i) / 2);
            poses[7 * i + 6] = Math.sin(p.headingRad(i) / 2);
        }
        double[] a2 = new double[2 * (n - 1)];
        double[] r2 = new double[2 * (n - 1)];
        for (int k = 0; k < n - 1; k++) {
            a2[2 * k] = angles[k];
            r2[2 * k] = rates[k];
        }
        return new BodyState(timeS, pts, poses, a2, r2);
    }
}
