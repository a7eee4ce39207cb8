package org.wormsim.model;

import java.util.Arrays;

/** Activation a ∈ [0, 1] of each of the four muscle cells at every joint; immutable. */
public final class MuscleActivations {
    private static final int ROWS = Muscle.values().length;
    private final double[] values;

    private MuscleActivations(double[] values) {
        this.values = values;
    }

    /** All cells relaxed. */
    public static MuscleActivations relaxed(int joints) {
        return new MuscleActivations(new double[joints * ROWS]);
    }

    /** From a joints × 4 array laid out joint-major in {@link Muscle} order; copied and checked. */
    public static MuscleActivations of(double[] jointMajor) {
        if (jointMajor.length % ROWS != 0) {
            throw new IllegalArgumentException("activation array length " + jointMajor.length + " not a multiple of 4");
        }
        for (int i = 0; i < jointMajor.length; i++) {
            double a = jointMajor[i];
            if (!(a >= 0 && a <= 1)) {
                throw new IllegalArgumentException("activation of joint " + (i / ROWS + 1) + " "
                        + Muscle.values()[i % ROWS] + " must be in [0, 1], got " + a);
            }
        }
        return new MuscleActivations(jointMajor.clone());
    }

    public int jointCount() {
        return values.length / ROWS;
    }

    /** Activation of {@code muscle} at joint {@code joint} (0-based). */
    public double get(int joint, Muscle muscle) {
        return values[joint * ROWS + muscle.ordinal()];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof MuscleActivations m && Arrays.equals(values, m.values);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(values);
    }
}
