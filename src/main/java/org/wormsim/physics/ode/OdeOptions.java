package org.wormsim.physics.ode;

/**
 * Numerical settings of the ODE engine that are not model parameters (the model lives in
 * {@link org.wormsim.model.WormConfig}); the defaults are the ones docs/PHYSICS.md validates.
 *
 * @param fittedDamping replace the damping b by the exponentially fitted b' = hk/(e^{hk/b} − 1) so
 *     that one implicit step is exact for a joint relaxing under a constant load
 * @param stiffnessFloor lower bound of the linearised joint stiffness, as a fraction of k_s
 * @param contactErp error reduction of the rows that hold support points on the agar
 * @param contactCfm constraint force mixing of those rows, internal units (their compliance: a
 *     regularisation of the rigid support, docs/PHYSICS.md §4.1)
 * @param gapFraction a joint whose anchor points separate by more than this fraction of the shorter
 *     adjacent segment fails the run (default 0.05; measurements may relax it to see the error)
 */
public record OdeOptions(boolean fittedDamping, double stiffnessFloor, double contactErp, double contactCfm,
        double gapFraction) {
    public OdeOptions {
        if (!(stiffnessFloor > 0)) {
            throw new IllegalArgumentException("stiffnessFloor must be > 0, got " + stiffnessFloor);
        }
        if (!(contactErp > 0 && contactErp <= 1)) {
            throw new IllegalArgumentException("contactErp must be in (0, 1], got " + contactErp);
        }
        if (!(gapFraction > 0)) {
            throw new IllegalArgumentException("gapFraction must be > 0, got " + gapFraction);
        }
        if (!(contactCfm >= 0)) {
            throw new IllegalArgumentException("contactCfm must be >= 0, got " + contactCfm);
        }
    }

    /** The validated defaults (docs/PHYSICS.md). */
    public static OdeOptions defaults() {
        return new OdeOptions(true, 0.1, 0.2, 1e-5, 0.05);
    }

    public OdeOptions withFittedDamping(boolean f) {
        return new OdeOptions(f, stiffnessFloor, contactErp, contactCfm, gapFraction);
    }

    public OdeOptions withGapFraction(double g) {
        return new OdeOptions(fittedDamping, stiffnessFloor, contactErp, contactCfm, g);
    }

    public OdeOptions withContactSoftness(double erp, double cfm) {
        return new OdeOptions(fittedDamping, stiffnessFloor, erp, cfm, gapFraction);
    }

    public OdeOptions withStiffnessFloor(double f) {
        return new OdeOptions(fittedDamping, f, contactErp, contactCfm, gapFraction);
    }
}
