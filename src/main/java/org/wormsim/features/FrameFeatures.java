package org.wormsim.features;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.skeleton.FrameStatus;

/**
 * Features of one frame (docs/FEATURES.md). Lengths are in the skeleton's unit (µm, or px when
 * the file is in pixels), times in s, angles in rad. Every value is NaN when the frame has no
 * skeleton (a coiled frame has one); velocities are NaN where no derivative could be taken ({@link TimeDerivative}).
 *
 * @param index frame index in the source
 * @param timeS time of the frame, s
 * @param status the frame's status in the skeleton file
 * @param length body length L (polyline length)
 * @param cx centroid x (arc-length weighted)
 * @param cy centroid y
 * @param vx centroid velocity x, per s
 * @param vy centroid velocity y, per s
 * @param speed |v|, per s
 * @param forwardVelocity v · u, u the principal axis oriented toward the head: &gt; 0 moving
 *     head first, &lt; 0 moving backward, per s
 * @param amplitudePercent width across the principal axis / L · 100
 * @param bendRad bend angle at joints 1 … N−1 (index 0 is joint 1), rad
 * @param angularVelocity d(bend)/dt at joints 1 … N−1, rad/s
 */
public record FrameFeatures(int index, double timeS, FrameStatus status, double length, double cx, double cy,
        double vx, double vy, double speed, double forwardVelocity, double amplitudePercent, double[] bendRad,
        double[] angularVelocity) {
    /** Number of scalar columns before the per-joint ones. */
    static final int SCALARS = 8;

    public FrameFeatures {
        bendRad = bendRad.clone();
        angularVelocity = angularVelocity.clone();
    }

    @Override
    public double[] bendRad() {
        return bendRad.clone();
    }

    @Override
    public double[] angularVelocity() {
        return angularVelocity.clone();
    }

    /** This frame with its velocities unknown (NaN): a centroid the camera follows says nothing of them. */
    public FrameFeatures withoutVelocity() {
        return new FrameFeatures(index, timeS, status, length, cx, cy, Double.NaN, Double.NaN, Double.NaN, Double.NaN,
                amplitudePercent, bendRad, angularVelocity);
    }

    /** Bend at joint {@code j}, 1-based. */
    public double bend(int j) {
        return bendRad[j - 1];
    }

    /** Whether the frame's status is ok; {@link #hasLine()} counts coiled frames too. */
    public boolean ok() {
        return status == FrameStatus.OK;
    }

    /** Whether the frame has a skeleton: ok, or coiled and fitted. */
    public boolean hasLine() {
        return status.hasLine();
    }

    /** Every feature value in the order of {@link #columnNames}. */
    public double[] values() {
        int j = bendRad.length;
        double[] v = new double[SCALARS + 2 * j];
        double[] s = {cx, cy, vx, vy, speed, forwardVelocity, amplitudePercent, length};
        System.arraycopy(s, 0, v, 0, SCALARS);
        System.arraycopy(bendRad, 0, v, SCALARS, j);
        System.arraycopy(angularVelocity, 0, v, SCALARS + j, j);
        return v;
    }

    /**
     * Column names of {@link #values()}, with the length unit in them, e.g. {@code cx_um},
     * {@code forward_velocity_um_per_s}, {@code bend_j01_rad}, {@code angvel_j01_rad_per_s}.
     */
    public static List<String> columnNames(String unit, int joints) {
        List<String> c = new ArrayList<>(List.of("cx_" + unit, "cy_" + unit, "vx_" + unit + "_per_s",
                "vy_" + unit + "_per_s", "speed_" + unit + "_per_s", "forward_velocity_" + unit + "_per_s",
                "amplitude_pct", "length_" + unit));
        for (int k = 1; k <= joints; k++) {
            c.add(String.format(java.util.Locale.ROOT, "bend_j%02d_rad", k));
        }
        for (int k = 1; k <= joints; k++) {
            c.add(String.format(java.util.Locale.ROOT, "angvel_j%02d_rad_per_s", k));
        }
        return c;
    }
}
