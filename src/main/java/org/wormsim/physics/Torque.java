package org.wormsim.physics;

/**
 * A joint torque with its D/V (about the agar normal) and L/R (lifting) components, N·m.
 */
public record Torque(double dv, double lr) {
    public static final Torque ZERO = new Torque(0, 0);

    public Torque plus(Torque o) {
        return new Torque(dv + o.dv, lr + o.lr);
    }

    public double magnitude() {
        return Math.hypot(dv, lr);
    }
}
