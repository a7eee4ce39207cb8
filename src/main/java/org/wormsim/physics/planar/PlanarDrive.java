package org.wormsim.physics.planar;

import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.JointTorqueModel;
import org.wormsim.physics.Torque;

/**
 * Each joint's muscle drive on the planar engine, u = Σ a_m dvSign_m cos α
 * ({@link JointTorqueModel#muscleUnit}), and with a force–velocity law
 * ({@link org.wormsim.model.ForceVelocity}) that law, linearised about the joint's bend rate ω₀ at the start of each step so that the step stays the
 * convex, piecewise-quadratic problem of {@link PlanarStepObjective} (a linearly implicit Euler step
 * of the nonlinear damper; first order in the step, like the rest of the scheme).
 * <p>
 * With A_V and A_D the summed activations of the ventral and dorsal cells of a joint, c = cos α,
 * F = F(|θ|) the cell force and g the Hill factor, the ventral cells shorten at v_V = c ω and the
 * dorsal ones at v_D = −c ω, and the D/V muscle torque M = c F [A_V g(v_V) − A_D g(v_D)] becomes, to
 * first order in ω − ω₀,
 * <pre>
 *   M ≈ F(|θ|) · u' − b_m ω,   u' = c [A_V (g − g' v)_V − A_D (g − g' v)_D],   b_m = −c² F(|θ₀|) (A_V g'_V + A_D g'_D) ≥ 0
 * </pre>
 * with every g and g' taken at ω₀: a drive u' in place of the muscle drive u and an extra damping
 * b_m. Since g − g' v ≤ 1, |u'| ≤ |u|, so the convexity bounds of {@link PlanarJointLaw} still hold.
 * It is {@link JointTorqueModel#linearised} with no L/R bend, summed by side and without allocating
 * on the step's path; calling that method instead changes the sums' rounding, and with it the fit
 * that made the n2 preset (scripts/fit-n2.sh would no longer reproduce it).
 */
final class PlanarDrive {
    private final JointTorqueModel model;
    private final boolean hill;
    private final double cos;
    private final double[] drive;
    private final double[] ventral;
    private final double[] dorsal;
    private MuscleActivations last;

    PlanarDrive(JointTorqueModel model, int joints) {
        this.model = model;
        this.hill = model.params().forceVelocity().active();
        this.cos = Math.cos(Math.toRadians(model.params().muscleAngleDeg()));
        this.drive = new double[joints];
        this.ventral = new double[joints];
        this.dorsal = new double[joints];
    }

    /**
     * Takes the activations of the coming steps.
     *
     * @throws IllegalArgumentException for another joint count, or a joint with a non-zero L/R drive
     *     (the planar engine bends D/V only)
     */
    void set(MuscleActivations a) {
        if (a == last) {
            return;
        }
        if (a.jointCount() != drive.length) {
            throw new IllegalArgumentException("activations for " + a.jointCount() + " joints, worm has " + drive.length);
        }
        for (int k = 0; k < drive.length; k++) {
            Torque u = model.muscleUnit(a, k);
            if (Math.abs(u.lr()) > 1e-12) {
                throw new IllegalArgumentException("planar engine drops the L/R muscle torque and accepts only "
                        + "left/right-symmetric activations; joint " + (k + 1) + " has L/R drive " + u.lr());
            }
            drive[k] = u.dv();
        }
        last = a;
        for (int k = 0; k < drive.length; k++) {
            double v = 0;
            double d = 0;
            for (Muscle m : Muscle.values()) {
                if (m.ventral()) {
                    v += a.get(k, m);
                } else {
                    d += a.get(k, m);
                }
            }
            ventral[k] = v;
            dorsal[k] = d;
        }
    }

    /** The drive of joint {@code k} at bend rate {@code omega} (rad/s): u, or u' with a force–velocity law. */
    double drive(int k, double omega) {
        if (!hill) {
            return drive[k];
        }
        double vV = cos * omega;
        double vD = -vV;
        return cos * (ventral[k] * (model.forceVelocityFactor(vV) - model.forceVelocitySlope(vV) * vV)
                - dorsal[k] * (model.forceVelocityFactor(vD) - model.forceVelocitySlope(vD) * vD));
    }

    /** The extra damping b_m (0 without a force–velocity law) of joint {@code k} at bend {@code theta} (rad) and rate {@code omega}, N·m·s/rad. */
    double damping(int k, double theta, double omega) {
        if (!hill) {
            return 0;
        }
        double vV = cos * omega;
        return -cos * cos * model.cellForce(Math.abs(theta))
                * (ventral[k] * model.forceVelocitySlope(vV) + dorsal[k] * model.forceVelocitySlope(-vV));
    }
}
