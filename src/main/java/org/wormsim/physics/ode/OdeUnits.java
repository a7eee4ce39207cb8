package org.wormsim.physics.ode;

/**
 * The internal units of the ODE world: length 100 µm, mass 1 µg, time 1 ms (raw SI makes
 * the exact solver fail; these scales keep masses, lengths and torques near 1). Derived: force
 * 1e-7 N, torque 1e-11 N·m, torsional damping 1e-14 N·m·s/rad, acceleration 100 m/s². Nothing
 * outside this package ever sees these units.
 */
final class OdeUnits {
    /** One internal length unit, in µm. */
    static final double LENGTH_UM = 100.0;
    /** One internal mass unit, in kg. */
    static final double MASS_KG = 1e-9;
    /** One internal time unit, in s. */
    static final double TIME_S = 1e-3;
    private static final double LENGTH_M = LENGTH_UM * 1e-6;
    /** One internal torque unit, N·m. */
    static final double TORQUE_NM = MASS_KG * LENGTH_M * LENGTH_M / (TIME_S * TIME_S);
    /** One internal torsional damping unit, N·m·s/rad. */
    static final double DAMPING_NMS = TORQUE_NM * TIME_S;
    /** One internal acceleration unit, m/s². */
    static final double ACCEL_MPS2 = LENGTH_M / (TIME_S * TIME_S);

    private OdeUnits() {
    }

    static double length(double um) {
        return um / LENGTH_UM;
    }

    static double toUm(double internal) {
        return internal * LENGTH_UM;
    }

    static double mass(double kg) {
        return kg / MASS_KG;
    }

    static double time(double s) {
        return s / TIME_S;
    }

    static double toSeconds(double internal) {
        return internal * TIME_S;
    }

    /** A rate per internal time unit to a rate per second. */
    static double ratePerSecond(double perInternal) {
        return perInternal / TIME_S;
    }

    static double torque(double nm) {
        return nm / TORQUE_NM;
    }

    static double damping(double nms) {
        return nms / DAMPING_NMS;
    }

    /** Force N → internal force (1e-7 N). */
    static double force(double n) {
        return n / (MASS_KG * LENGTH_M / (TIME_S * TIME_S));
    }

    /** Linear damping N·s/m → internal force per internal velocity (1e-6 N·s/m). */
    static double linearDamping(double nsPerM) {
        return nsPerM / (MASS_KG / TIME_S);
    }

    static double velocity(double mPerS) {
        return length(mPerS * 1e6) / time(1);
    }

    static double accel(double mps2) {
        return mps2 / ACCEL_MPS2;
    }
}
