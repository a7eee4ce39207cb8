package org.wormsim.model;

/**
 * Joint torque parameters of docs/MODEL.md §2, Table 2. All torque-scale quantities at the joint, SI.
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param fMaxNm largest muscle-cell force at resting length F_max, N·m
 * @param thetaMaxRad bend at which a fully active pair balances the restoring torques θ_max, rad
 * @param cuticleStiffnessNmPerRad cuticle torsional spring constant k_s, N·m/rad; the spring
 *     torque is 0.8 k_s θ
 * @param pressureNm hydrostatic pressure torque magnitude k_p, N·m (paper: 0.2 k_s θ_max)
 * @param dampingNmsPerRad torsional damping b, N·m·s/rad
 * @param pressureSmoothingRad ε: pressure is scaled by min(1, |θ|/ε) so it vanishes smoothly at
 *     straight, rad, &gt; 0
 * @param muscleAngleDeg angle of each muscle row from the D/V midline, degrees
 * @param forceVelocity how an active cell's force falls as it shortens faster ({@link ForceVelocity})
 */
public record Muscles(
        double fMaxNm,
        double thetaMaxRad,
        double cuticleStiffnessNmPerRad,
        double pressureNm,
        double dampingNmsPerRad,
        double pressureSmoothingRad,
        double muscleAngleDeg,
        ForceVelocity forceVelocity) {
    public Muscles {
        Check.range("fMaxNm", fMaxNm, 1e-16, 1e-9, "10^-4 to 400 times an adult's 2.5e-12 N·m");
        Check.range("thetaMaxRad", thetaMaxRad, 0.01, Math.PI / 2, "a joint balances between 0.6° and a right angle");
        Check.range("cuticleStiffnessNmPerRad", cuticleStiffnessNmPerRad, 1e-15, 1e-8,
                "10^-4 to 1000 times an adult's 1e-11 N·m/rad");
        Check.range("pressureNm", pressureNm, 0, 1e-9, "at most 1000 times an adult's 6.3e-13 N·m");
        Check.range("dampingNmsPerRad", dampingNmsPerRad, 1e-17, 1e-10, "10^-4 to 500 times an adult's 2e-13 N·m·s/rad");
        Check.range("pressureSmoothingRad", pressureSmoothingRad, 1e-4, 1, "a smoothing angle, 0.006° to 57°");
        Check.range("muscleAngleDeg", muscleAngleDeg, 0, 85, "at 90° the rows pull along the midline and bend nothing");
        Check.present("forceVelocity", forceVelocity);
    }
}
