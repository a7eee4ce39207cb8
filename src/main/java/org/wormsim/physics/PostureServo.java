package org.wormsim.physics;

import org.wormsim.model.Muscles;

/**
 * The stiff joint servo with which a measured posture is replayed through the physics: each joint's
 * torque is τ = −K (θ − θ*) toward the target bend θ*, in place of the muscles, so the body takes the
 * measured shape and the medium alone decides where it goes (prescribed shape, free rigid motion, as
 * in ElegansBot; Chung, Chang &amp; Kim 2024).
 *
 * <p>K = {@value #GAIN} (k_s + b/h), k_s the cuticle stiffness, b the joint damping, h the step.
 * Integrated implicitly over a step (backward Euler), a joint under an outside torque τ_ext ends
 * the step within (τ_ext + b ω*)/K of its target, ω* the target's rate: with K a thousand times the
 * body's own stiffness plus damping per step, the shape follows the target to 10⁻³ of the bend the
 * body's own elasticity would hold against the same torque. The cuticle spring, pressure and damping
 * still act, their work now done by the servo.
 */
public final class PostureServo {
    /** K over the body's own stiffness k_s + b/h. */
    public static final double GAIN = 1000;

    private PostureServo() {
    }

    /** K for {@code muscles} at step {@code stepS}, N·m/rad. */
    public static double stiffnessNmPerRad(Muscles muscles, double stepS) {
        return GAIN * (muscles.cuticleStiffnessNmPerRad() + muscles.dampingNmsPerRad() / stepS);
    }
}
