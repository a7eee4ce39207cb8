package org.wormsim.physics.planar;

/**
 * Solver settings of the planar engine that are not model parameters.
 *
 * @param frictionSmoothingUmPerS ε, µm/s: Coulomb friction is exact for contacts sliding faster
 *     than ε; below it the force ramps linearly (a stuck contact can creep at most ε), &gt; 0
 * @param fittedDamping use the exponentially fitted joint damping b' = hk/(e^{hk/b} − 1) instead of b
 *     (backward Euler only; it makes an isolated joint's relaxation exact in the step)
 * @param maxNewtonIterations cap on Newton iterations per step, ≥ 1
 */
public record PlanarOptions(double frictionSmoothingUmPerS, boolean fittedDamping, int maxNewtonIterations) {
    /** The validated defaults (see docs/PHYSICS.md). */
    public static final PlanarOptions DEFAULT = new PlanarOptions(1e-3, true, 200);

    public PlanarOptions {
        if (!(frictionSmoothingUmPerS > 0) || Double.isInfinite(frictionSmoothingUmPerS)) {
            throw new IllegalArgumentException("frictionSmoothingUmPerS must be > 0, got " + frictionSmoothingUmPerS);
        }
        if (maxNewtonIterations < 1) {
            throw new IllegalArgumentException("maxNewtonIterations must be >= 1, got " + maxNewtonIterations);
        }
    }

    public PlanarOptions withFrictionSmoothing(double umPerS) {
        return new PlanarOptions(umPerS, fittedDamping, maxNewtonIterations);
    }

    public PlanarOptions withFittedDamping(boolean fitted) {
        return new PlanarOptions(frictionSmoothingUmPerS, fitted, maxNewtonIterations);
    }
}
