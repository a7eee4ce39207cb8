package org.wormsim.control;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.model.Body;

/**
 * A measured posture sequence on the model's joints, what a replay drives the body with: frames of
 * turning angles of a body of the same length cut into M equal segments, at a frame rate, each
 * resampled onto the model's own segments ({@link #resample}) and interpolated linearly in time
 * between frames; before the first frame and after the last the nearest frame holds. Immutable.
 */
public final class BendTrack {
    private final double fps;
    private final List<double[]> bends;

    /**
     * @param uniformAnglesRad per frame, the turning angle of each of the M − 1 joints of a body cut
     *     into M equal segments, head first, rad; every frame as long, at least one frame
     * @param fps frames per second, &gt; 0
     */
    public BendTrack(List<double[]> uniformAnglesRad, double fps, Body body) {
        if (uniformAnglesRad.isEmpty() || !(fps > 0) || !Double.isFinite(fps)) {
            throw new IllegalArgumentException("a bend track needs a frame and fps > 0, got "
                    + uniformAnglesRad.size() + " frames at " + fps);
        }
        this.fps = fps;
        List<double[]> b = new ArrayList<>(uniformAnglesRad.size());
        for (double[] a : uniformAnglesRad) {
            if (a.length != uniformAnglesRad.get(0).length) {
                throw new IllegalArgumentException("every frame needs " + uniformAnglesRad.get(0).length + " angles");
            }
            b.add(resample(a, body));
        }
        this.bends = List.copyOf(b);
    }

    /** Frames per second. */
    public double fps() {
        return fps;
    }

    public int frameCount() {
        return bends.size();
    }

    /** Time of the last frame, s (frame 0 at t = 0). */
    public double durationS() {
        return (bends.size() - 1) / fps;
    }

    /** Frame {@code k}'s bends on the model's joints, rad (a copy). */
    public double[] frame(int k) {
        return bends.get(k).clone();
    }

    /** The bends on the model's joints at time {@code timeS}, rad: linear between the frames around it. */
    public double[] bendsAt(double timeS) {
        double u = timeS * fps;
        if (!(u > 0)) {
            return frame(0);
        }
        int k = (int) Math.floor(u);
        if (k >= bends.size() - 1) {
            return frame(bends.size() - 1);
        }
        double w = u - k;
        double[] a = bends.get(k);
        double[] b = bends.get(k + 1);
        double[] out = new double[a.length];
        for (int j = 0; j < a.length; j++) {
            out[j] = a[j] + w * (b[j] - a[j]);
        }
        return out;
    }

    /**
     * The joint angles of {@code body} that follow the bends {@code uniformAnglesRad} of a body of
     * the same length cut into {@code uniformAnglesRad.length + 1} equal segments: uniform segment
     * i's heading H_i = Σ_{j<i} a_j is taken to hold at its midpoint, each of the model's segments
     * takes H linearly interpolated at its own midpoint (held beyond the first and last midpoints),
     * and its joint angles are the differences of neighbouring headings. On a body cut as the
     * uniform one this gives back {@code uniformAnglesRad} exactly.
     */
    public static double[] resample(double[] uniformAnglesRad, Body body) {
        int m = uniformAnglesRad.length + 1;
        double[] h = new double[m];
        for (int i = 1; i < m; i++) {
            h[i] = h[i - 1] + uniformAnglesRad[i - 1];
        }
        int n = body.segmentCount();
        double[] heading = new double[n];
        double total = body.lengthUm();
        double start = 0;
        for (int i = 0; i < n; i++) {
            double mid = (start + body.segment(i).lengthUm() / 2) / total;
            start += body.segment(i).lengthUm();
            double u = mid * m - 0.5; // in units of uniform segments, 0 at the first midpoint
            int j = (int) Math.floor(u);
            if (j < 0) {
                heading[i] = h[0];
            } else if (j >= m - 1) {
                heading[i] = h[m - 1];
            } else {
                heading[i] = h[j] + (u - j) * (h[j + 1] - h[j]);
            }
        }
        double[] a = new double[n - 1];
        for (int k = 0; k < n - 1; k++) {
            a[k] = heading[k + 1] - heading[k];
        }
        return a;
    }
}
