package org.wormsim.fit;

/**
 * What a target says about one feature: its value (one per joint for a profile) and the scale by
 * which a difference is normalised (docs/FIT.md, "Objective").
 *
 * @param values the target's value, or its per-joint values for a profile
 * @param scales the normalising scale of each value, &gt; 0, in the feature's unit
 * @param basis where the scale comes from, in words (e.g. "sd over 181 frames")
 */
public record Goal(double[] values, double[] scales, String basis) {
    public Goal {
        values = values.clone();
        scales = scales.clone();
        if (values.length == 0 || values.length != scales.length) {
            throw new IllegalArgumentException("need one scale per value");
        }
        for (int i = 0; i < values.length; i++) {
            if (!Double.isFinite(values[i]) || !(scales[i] > 0) || !Double.isFinite(scales[i])) {
                throw new IllegalArgumentException("goal value " + values[i] + " ± " + scales[i] + " unusable");
            }
        }
    }

    static Goal scalar(double value, double scale, String basis) {
        return new Goal(new double[] {value}, new double[] {scale}, basis);
    }

    @Override
    public double[] values() {
        return values.clone();
    }

    @Override
    public double[] scales() {
        return scales.clone();
    }

    /**
     * The profile summed over runs of {@code jointsPerGroup} consecutive joints (the last run may be
     * shorter): each group's value is the sum of its values and its scale the sum of its scales,
     * the scale of a sum whose terms err together (neighbouring joints lie on one wave, so their
     * sampling errors are correlated). {@code jointsPerGroup} 1 gives this goal.
     */
    Goal grouped(int jointsPerGroup) {
        return jointsPerGroup == 1 ? this
                : new Goal(groupSums(values, jointsPerGroup), groupSums(scales, jointsPerGroup), basis);
    }

    /** Sums of runs of {@code n} consecutive values (the last run may be shorter). */
    static double[] groupSums(double[] v, int n) {
        double[] g = new double[(v.length + n - 1) / n];
        for (int i = 0; i < v.length; i++) {
            g[i / n] += v[i];
        }
        return g;
    }

    /** Mean over the values of ((measured − value) / scale)²; NaN measured values give NaN. */
    double meanSquaredZ(double[] measured) {
        if (measured.length != values.length) {
            return Double.NaN;
        }
        double s = 0;
        for (int i = 0; i < values.length; i++) {
            double z = (measured[i] - values[i]) / scales[i];
            s += z * z;
        }
        return s / values.length;
    }
}
