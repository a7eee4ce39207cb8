package org.wormsim.model;

/**
 * A posture of the body lying flat on the agar, where a run starts: the head tip's position, the
 * direction of the first segment and every joint's D/V bend. Segment i + 1 points along
 * φ_{i+1} = φ_i + θ_i (the posterior segment's rotation relative to the anterior one, counter-clockwise
 * seen from above), with φ_0 = {@code firstSegmentRad}.
 *
 * @param headXUm x of the head tip, µm
 * @param headYUm y of the head tip, µm
 * @param firstSegmentRad direction of segment 1's axis from the head tip toward the tail, rad
 *     counter-clockwise from +x
 * @param bendsRad the D/V bend θ_k of every joint, head first, rad (copied)
 */
public record LyingPose(double headXUm, double headYUm, double firstSegmentRad, double[] bendsRad) {
    public LyingPose {
        if (!Double.isFinite(headXUm) || !Double.isFinite(headYUm) || !Double.isFinite(firstSegmentRad)) {
            throw new IllegalArgumentException("a pose needs a finite head position and direction");
        }
        bendsRad = bendsRad.clone();
        for (double b : bendsRad) {
            if (!(Math.abs(b) <= Math.PI)) {
                throw new IllegalArgumentException("a bend must be within ±π, got " + b);
            }
        }
    }

    /** The bends (a copy). */
    @Override
    public double[] bendsRad() {
        return bendsRad.clone();
    }

    /** Direction of every segment's axis, head → tail, rad: φ_0 and the running sums of the bends. */
    public double[] segmentDirectionsRad() {
        double[] phi = new double[bendsRad.length + 1];
        phi[0] = firstSegmentRad;
        for (int k = 0; k < bendsRad.length; k++) {
            phi[k + 1] = phi[k] + bendsRad[k];
        }
        return phi;
    }
}
