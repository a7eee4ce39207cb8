package org.wormsim.physics.planar;

import java.util.Arrays;
import org.wormsim.base.ConfigException;
import org.wormsim.model.Muscles;
import org.wormsim.physics.JointTorqueModel;

/**
 * The D/V component of the joint's elastic torque M + S + P ({@link JointTorqueModel}) as a scalar,
 * allocation-free function of the bend θ (rad) and the joint's muscle drive u = Σ a_m dvSign_m cos α
 * (from {@link JointTorqueModel#muscleUnit}), for the planar engine where the L/R bend is zero:
 *
 * <pre>
 *   τ(θ) = u·max(0, s|θ| + F_max) − 0.8 k_s θ − k_p sign(θ) min(1, |θ|/ε),   s = 0.5 k_s − F_max/θ_max
 * </pre>
 *
 * τ is piecewise linear in θ. Its breakpoints ({@link #breakpoints()}) are −ε, 0 and ε (pressure)
 * and, when s &lt; 0, ±θ₀ with θ₀ = F_max/|s| (where a cell's force reaches zero); its stiffness
 * k = −dτ/dθ is constant on each piece. Piece p ({@link #piece}) is the interval between breakpoint
 * p − 1 and breakpoint p (a θ exactly on a breakpoint belongs to the piece on its left).
 *
 * <p>The joint energy E(θ) = −∫τ dθ is convex only where k ≥ 0. On the side opposite to an active
 * pair, inside θ₀, k = 0.8 k_s − |u s| can be negative (strong muscles on a soft cuticle);
 * {@link #minStiffness} and {@link #maxStiffness} bound k over every admissible drive so that the
 * step solver can keep each step's problem convex.
 */
final class PlanarJointLaw {
    private final double slope;
    private final double fMax;
    private final double spring;
    private final double pressure;
    private final double eps;
    private final double damping;
    private final double[] breaks;
    /** The breakpoints as fields for {@link #piece} (its hottest caller), +∞ past the last one. */
    private final double b0;
    private final double b1;
    private final double b2;
    private final double b3;
    private final double b4;
    /** Per piece: the sign of θ on it, whether the cells pull there (|θ| &lt; θ₀), whether pressure is in its linear band. */
    private final double[] side;
    private final boolean[] pulling;
    private final boolean[] band;

    PlanarJointLaw(JointTorqueModel model) {
        Muscles p = model.params();
        this.slope = model.cellForceSlope();
        this.fMax = p.fMaxNm();
        this.spring = JointTorqueModel.SPRING_SHARE * p.cuticleStiffnessNmPerRad();
        this.pressure = p.pressureNm();
        this.eps = p.pressureSmoothingRad();
        this.damping = p.dampingNmsPerRad();
        double zero = model.zeroForceBendRad();
        double[] b = Double.isInfinite(zero) ? new double[] {-eps, 0, eps} : new double[] {-zero, -eps, 0, eps, zero};
        Arrays.sort(b);
        this.breaks = Arrays.stream(b).distinct().toArray();
        double[] padded = Arrays.copyOf(breaks, 5);
        Arrays.fill(padded, breaks.length, 5, Double.POSITIVE_INFINITY);
        b0 = padded[0];
        b1 = padded[1];
        b2 = padded[2];
        b3 = padded[3];
        b4 = padded[4];
        int pieces = breaks.length + 1;
        side = new double[pieces];
        pulling = new boolean[pieces];
        band = new boolean[pieces];
        for (int q = 0; q < pieces; q++) {
            double lo = q == 0 ? breaks[0] - 1 : breaks[q - 1];
            double hi = q == breaks.length ? breaks[breaks.length - 1] + 1 : breaks[q];
            double mid = 0.5 * (lo + hi);
            side[q] = Math.signum(mid);
            pulling[q] = Math.abs(mid) < zero;
            band[q] = Math.abs(mid) < eps;
        }
    }

    /** Elastic D/V torque M + S + P at bend {@code theta} with muscle drive {@code u}, N·m. */
    double torque(double theta, double u) {
        double a = Math.abs(theta);
        double pr = a >= eps ? pressure * Math.signum(theta) : pressure * theta / eps;
        return u * Math.max(0, slope * a + fMax) - spring * theta - pr;
    }

    /** Local stiffness k = −dτ/dθ on the piece containing {@code theta}, N·m/rad. */
    double stiffness(double theta, double u) {
        return stiffnessOnPiece(u, piece(theta));
    }

    /**
     * Torque of the linear piece {@code piece} (see {@link #piece}) extended to all θ; equals
     * {@link #torque} when θ lies on that piece.
     */
    double torqueOnPiece(double theta, double u, int piece) {
        double muscle = pulling[piece] ? u * (slope * side[piece] * theta + fMax) : 0;
        double pr = band[piece] ? pressure * theta / eps : pressure * side[piece];
        return muscle - spring * theta - pr;
    }

    /** Stiffness −dτ/dθ of linear piece {@code piece}. */
    double stiffnessOnPiece(double u, int piece) {
        double k = spring - (pulling[piece] ? u * slope * side[piece] : 0);
        return band[piece] ? k + pressure / eps : k;
    }

    /** Index of the linear piece of τ containing {@code theta}: the number of breakpoints below it. */
    int piece(double theta) {
        return (theta > b0 ? 1 : 0) + (theta > b1 ? 1 : 0) + (theta > b2 ? 1 : 0) + (theta > b3 ? 1 : 0)
                + (theta > b4 ? 1 : 0);
    }

    /** The breakpoints of τ in increasing order (a copy), rad. */
    double[] breakpoints() {
        return breaks.clone();
    }

    /** Number of breakpoints; piece indices run from 0 to this. */
    int breakpointCount() {
        return breaks.length;
    }

    /** Breakpoint {@code i} (0-based, increasing), rad. */
    double breakpoint(int i) {
        return breaks[i];
    }

    /** The least stiffness of any piece for any drive |u| ≤ {@code maxDrive}, N·m/rad (may be negative). */
    double minStiffness(double maxDrive) {
        double m = Double.POSITIVE_INFINITY;
        for (int q = 0; q < side.length; q++) {
            m = Math.min(m, Math.min(stiffnessOnPiece(maxDrive, q), stiffnessOnPiece(-maxDrive, q)));
        }
        return m;
    }

    /** The largest stiffness of any piece for any drive |u| ≤ {@code maxDrive}, N·m/rad. */
    double maxStiffness(double maxDrive) {
        double m = Double.NEGATIVE_INFINITY;
        for (int q = 0; q < side.length; q++) {
            m = Math.max(m, Math.max(stiffnessOnPiece(maxDrive, q), stiffnessOnPiece(-maxDrive, q)));
        }
        return m;
    }

    /** Torsional damping b, N·m·s/rad. */
    double damping() {
        return damping;
    }

    /**
     * Exponentially fitted damping b' = h k e^{−hk/b} / (1 − e^{−hk/b}): with it, one backward-Euler
     * step of b θ' = −k (θ − θ_eq) reproduces the exact decay e^{−hk/b} for any step h. Falls back to
     * b when hk/b is tiny or k ≤ 0.
     */
    double fittedDamping(double h, double k) {
        return fittedDamping(h, k, damping);
    }

    /** {@link #fittedDamping(double, double)} for a joint damped by {@code b} instead of the law's own b. */
    double fittedDamping(double h, double k, double b) {
        double z = h * k / b;
        if (!(z > 1e-6)) {
            return b;
        }
        return h * k / Math.expm1(z);
    }

    /**
     * The number m of solver sub-steps per physics step h that keeps every step's minimisation
     * strictly convex. The joint term of Φ has curvature h'(h' k + b') in the joint rate (sub-step
     * h', stiffness k of the piece, damping b'); every other term is positive semi-definite and the
     * inertia is positive definite. So Φ is strictly convex when h' k_min + b' &gt; 0 for the least
     * stiffness k_min any admissible drive |u| ≤ 2 cos α gives ({@link #minStiffness}).
     * m is the least whole number with (h/m)·max(0, −k_min) ≤ b'/2, b' taken at the largest
     * stiffness (where the fitted damping is smallest). For the paper's constants k_min &gt; 0 and
     * m = 1; strong muscles on a soft cuticle with little damping need more.
     */
    int convexSubSteps(double h, boolean fitted, double muscleAngleDeg) {
        double maxDrive = 2 * Math.cos(Math.toRadians(muscleAngleDeg));
        double kMin = minStiffness(maxDrive);
        if (kMin >= 0) {
            return 1;
        }
        double kMax = maxStiffness(maxDrive);
        for (int m = 1; m <= PlanarWorm.MAX_SUB_STEPS; m++) {
            double hs = h / m;
            double b = fitted ? fittedDamping(hs, kMax) : damping();
            if (hs * -kMin <= 0.5 * b) {
                return m;
            }
        }
        throw new ConfigException("muscles", String.format(java.util.Locale.ROOT, "the joints' least stiffness under"
                + " full drive, %.3g N·m/rad, would need more than %d solver sub-steps per physics step: the muscles"
                + " are too strong for the cuticle and the damping (lower muscles.fMaxNm, or raise"
                + " muscles.cuticleStiffnessNmPerRad or muscles.dampingNmsPerRad)", kMin, PlanarWorm.MAX_SUB_STEPS));
    }
}
