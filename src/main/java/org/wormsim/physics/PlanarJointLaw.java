package org.wormsim.physics;

import org.wormsim.model.Muscles;

/**
 * The D/V component of the SPEC §2 elastic joint torque M + S + P as a scalar, allocation-free
 * function of the bend θ (rad) and the joint's muscle drive u = Σ a_m dvSign_m cos α (from
 * {@link JointTorqueModel#muscleUnit}), for the planar engine where the L/R bend is zero:
 *
 * <pre>
 *   τ(θ) = u·(s|θ| + F_max) − 0.8 k_s θ − k_p sign(θ) min(1, |θ|/ε),   s = 0.5 k_s − F_max/θ_max
 * </pre>
 *
 * τ is piecewise linear in θ with breakpoints at −ε, 0 and ε ({@link #piece}); its stiffness
 * k = −dτ/dθ is piecewise constant. For |u| ≤ 2 cos α and the Table 2 constants k ≥ 0.8 k_s − 2 cos α |s|
 * &gt; 0, so the joint energy is convex, which the planar step solver relies on.
 */
final class PlanarJointLaw {
    private final double slope;
    private final double fMax;
    private final double spring;
    private final double pressure;
    private final double eps;
    private final double damping;

    PlanarJointLaw(JointTorqueModel model) {
        Muscles p = model.params();
        this.slope = model.cellForceSlope();
        this.fMax = model.cellForce(0);
        this.spring = JointTorqueModel.SPRING_SHARE * p.cuticleStiffnessNmPerRad();
        this.pressure = p.pressureNm();
        this.eps = p.pressureSmoothingRad();
        this.damping = p.dampingNmsPerRad();
    }

    /** Elastic D/V torque M + S + P at bend {@code theta} with muscle drive {@code u}, N·m. */
    double torque(double theta, double u) {
        double a = Math.abs(theta);
        double pr = a >= eps ? pressure * Math.signum(theta) : pressure * theta / eps;
        return u * (slope * a + fMax) - spring * theta - pr;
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
        double a = piece <= 1 ? -theta : theta;
        double pr = piece == 0 ? -pressure : piece == 3 ? pressure : pressure * theta / eps;
        return u * (slope * a + fMax) - spring * theta - pr;
    }

    /** Stiffness −dτ/dθ of linear piece {@code piece}. */
    double stiffnessOnPiece(double u, int piece) {
        double k = spring + (piece <= 1 ? u * slope : -u * slope);
        return piece == 1 || piece == 2 ? k + pressure / eps : k;
    }

    /** Index (0–3) of the linear piece of τ containing {@code theta}: (−∞,−ε], (−ε,0], (0,ε), [ε,∞). */
    int piece(double theta) {
        if (theta <= -eps) {
            return 0;
        }
        if (theta <= 0) {
            return 1;
        }
        return theta < eps ? 2 : 3;
    }

    /** Pressure smoothing ε, rad: the breakpoints of τ are −ε, 0 and ε. */
    double band() {
        return eps;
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
        double z = h * k / damping;
        if (!(z > 1e-6)) {
            return damping;
        }
        return h * k / Math.expm1(z);
    }
}
