package org.wormsim.physics;

import org.wormsim.model.ForceVelocity;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Muscles;

/**
 * The joint torque of docs/MODEL.md §2, T = M + S + P + D, as pure functions of the joint angle vector
 * θ = (θ_dv, θ_lr), its rate ω and the activations; SI units, no engine state.
 * <ul>
 * <li>Muscle: M = Σ_m a_m F(|θ|) n̂_m, n̂_m = (dv·cos α, lr·sin α), with the linear Hill relation
 * F(|θ|) = max(0, s|θ| + F_max), s = 0.5 k_s − F_max/θ_max. A cell pulls and never pushes: where
 * the straight line would give a negative force (|θ| beyond θ₀ = F_max/|s| when s &lt; 0; 0.845 rad
 * for the paper's constants) the force is 0. Without that floor, a bend opposite to a strongly active
 * pair (u|s| &gt; 0.8 k_s, u = Σ a_m cos α) has a negative net stiffness and an unstable equilibrium
 * at a negative cell force, beyond which the bend grows exponentially at the rate (u|s| − 0.8 k_s)/b:
 * the body folds through itself (docs/MODEL.md, "Muscle").</li>
 * <li>Cuticle spring: S = −0.8 k_s θ.</li>
 * <li>Pressure: P = −k_p θ/|θ| · min(1, |θ|/ε) — constant magnitude k_p beyond ε, fading linearly to
 * zero at straight so its direction is never undefined.</li>
 * <li>Damping: D = −b ω.</li>
 * </ul>
 */
public final class JointTorqueModel {
    /** Fraction of k_s carried by the cuticle spring (the rest of the θ_max balance is pressure). */
    public static final double SPRING_SHARE = 0.8;

    private final Muscles p;
    private final double cosA;
    private final double sinA;

    public JointTorqueModel(Muscles params) {
        this.p = params;
        double a = Math.toRadians(params.muscleAngleDeg());
        this.cosA = Math.cos(a);
        this.sinA = Math.sin(a);
    }

    public Muscles params() {
        return p;
    }

    /** Force of one fully active cell at bend magnitude {@code absTheta} (rad ≥ 0), N·m; never negative. */
    public double cellForce(double absTheta) {
        return Math.max(0, cellForceSlope() * absTheta + p.fMaxNm());
    }

    /** s = 0.5 k_s − F_max/θ_max, the slope of the linear Hill relation where the force is positive, N·m/rad. */
    public double cellForceSlope() {
        return 0.5 * p.cuticleStiffnessNmPerRad() - p.fMaxNm() / p.thetaMaxRad();
    }

    /** d F / d|θ| at bend magnitude {@code absTheta}: s below the zero-force bend, 0 beyond it, N·m/rad. */
    public double cellForceSlope(double absTheta) {
        return absTheta < zeroForceBendRad() ? cellForceSlope() : 0;
    }

    /** θ₀ = F_max/|s|, the bend magnitude at which a cell's force reaches 0 (∞ when s ≥ 0), rad. */
    public double zeroForceBendRad() {
        double s = cellForceSlope();
        return s < 0 ? p.fMaxNm() / -s : Double.POSITIVE_INFINITY;
    }

    /**
     * Hill's force–velocity factor g(v) of {@link org.wormsim.model.ForceVelocity} at shortening rate
     * {@code v} (rad/s; negative: lengthening): 1 without a force–velocity law.
     */
    public double forceVelocityFactor(double v) {
        ForceVelocity fv = p.forceVelocity();
        if (!fv.active() || v <= 0) {
            return 1;
        }
        double x = v / fv.maxShorteningRadPerS();
        return x >= 1 ? 0 : (1 - x) / (1 + x / fv.curvature());
    }

    /** dg/dv at shortening rate {@code v}, s/rad (0 while lengthening, beyond v_max, or without the law). */
    public double forceVelocitySlope(double v) {
        ForceVelocity fv = p.forceVelocity();
        if (!fv.active() || v <= 0) {
            return 0;
        }
        double x = v / fv.maxShorteningRadPerS();
        if (x >= 1) {
            return 0;
        }
        double d = 1 + x / fv.curvature();
        return -(1 + 1 / fv.curvature()) / (d * d * fv.maxShorteningRadPerS());
    }

    /**
     * The muscle torque under the force–velocity law, linearised in the bend rate ω about ω₀ =
     * ({@code dvRate}, {@code lrRate}) (a linearly implicit step of the nonlinear damper). With
     * v_m = n̂_m·ω₀ and g, g' at v_m, M(θ, ω) ≈ u'·F(|θ|) − diag(b_dv, b_lr) ω + c:
     * u' = Σ a_m (g_m − g'_m v_m) n̂_m, b = −F(|θ|) Σ a_m g'_m n̂_m² per axis (≥ 0), and c the
     * off-diagonal part F Σ a_m g'_m n_dv n_lr (ω₀_lr, ω₀_dv), taken at ω₀.
     *
     * @param unit u', in place of {@link #muscleUnit}
     * @param dampingDv b_dv, N·m·s/rad
     * @param dampingLr b_lr, N·m·s/rad
     * @param cross c, N·m
     */
    public record LinearisedMuscle(Torque unit, double dampingDv, double dampingLr, Torque cross) {
    }

    /** {@link LinearisedMuscle} at joint {@code joint}, bend (dv, lr) rad and bend rate (dvRate, lrRate) rad/s. */
    public LinearisedMuscle linearised(MuscleActivations a, int joint, double dv, double lr, double dvRate,
            double lrRate) {
        double f = cellForce(Math.hypot(dv, lr));
        double udv = 0;
        double ulr = 0;
        double bdv = 0;
        double blr = 0;
        double gCross = 0;
        for (Muscle m : Muscle.values()) {
            double am = a.get(joint, m);
            double ndv = m.dvSign() * cosA;
            double nlr = m.lrSign() * sinA;
            double v = ndv * dvRate + nlr * lrRate;
            double g = forceVelocityFactor(v);
            double d = forceVelocitySlope(v);
            udv += am * (g - d * v) * ndv;
            ulr += am * (g - d * v) * nlr;
            bdv -= f * am * d * ndv * ndv;
            blr -= f * am * d * nlr * nlr;
            gCross += f * am * d * ndv * nlr;
        }
        return new LinearisedMuscle(new Torque(udv, ulr), bdv, blr, new Torque(gCross * lrRate, gCross * dvRate));
    }

    /** Unit pulling direction of one muscle row, as (D/V, L/R) components. */
    public Torque direction(Muscle m) {
        return new Torque(m.dvSign() * cosA, m.lrSign() * sinA);
    }

    /** Muscle torque M at joint {@code joint} for the given bend. */
    public Torque muscle(MuscleActivations a, int joint, double dv, double lr) {
        Torque u = muscleUnit(a, joint);
        double f = cellForce(Math.hypot(dv, lr));
        return new Torque(u.dv() * f, u.lr() * f);
    }

    /** Σ a_m n̂_m at a joint: the muscle torque per unit cell force. */
    public Torque muscleUnit(MuscleActivations a, int joint) {
        double sdv = 0;
        double slr = 0;
        for (Muscle m : Muscle.values()) {
            double am = a.get(joint, m);
            sdv += am * m.dvSign() * cosA;
            slr += am * m.lrSign() * sinA;
        }
        return new Torque(sdv, slr);
    }

    /** Cuticle spring S = −0.8 k_s θ. */
    public Torque spring(double dv, double lr) {
        double k = SPRING_SHARE * p.cuticleStiffnessNmPerRad();
        return new Torque(-k * dv, -k * lr);
    }

    /** Hydrostatic pressure P = −k_p θ/|θ| · min(1, |θ|/ε). */
    public Torque pressure(double dv, double lr) {
        double mag = Math.hypot(dv, lr);
        if (mag == 0) {
            return Torque.ZERO;
        }
        double scale = p.pressureNm() * Math.min(1.0, mag / p.pressureSmoothingRad()) / mag;
        return new Torque(-scale * dv, -scale * lr);
    }

    /** Damping D = −b ω. */
    public Torque damping(double dvRate, double lrRate) {
        return new Torque(-p.dampingNmsPerRad() * dvRate, -p.dampingNmsPerRad() * lrRate);
    }

    /** The angle-dependent part M + S + P (everything but damping). */
    public Torque elastic(MuscleActivations a, int joint, double dv, double lr) {
        return muscle(a, joint, dv, lr).plus(spring(dv, lr)).plus(pressure(dv, lr));
    }

    /** Total T = M + S + P + D. */
    public Torque total(MuscleActivations a, int joint, double dv, double lr, double dvRate, double lrRate) {
        return elastic(a, joint, dv, lr).plus(damping(dvRate, lrRate));
    }
}
