package org.wormsim.physics;

import java.util.Locale;

/**
 * How one measured run's gait differs from a base run's, in the terms of docs/PHYSICS.md's comparison
 * tables: relative differences (other − base)/base of the forward speed, the amplitude and each
 * joint's mean |bend|, and the correlation of the two mean-|bend| profiles. Both runs are measured by
 * the feature extractor ({@link EngineGait}).
 *
 * @param base the run the differences are relative to
 * @param other the run compared with it
 */
public record GaitDeviation(EngineGait base, EngineGait other) {
    /** Relative difference of the mean forward speed. */
    public double speed() {
        return other.features().meanForwardSpeedUmPerS() / base.features().meanForwardSpeedUmPerS() - 1;
    }

    /** Relative difference of the mean amplitude. */
    public double amplitude() {
        return other.features().amplitudePercent() / base.features().amplitudePercent() - 1;
    }

    /** Relative difference of the mean |bend| at joint J{@code joint} (1-based). */
    public double bend(int joint) {
        return other.features().meanAbsBendRad(joint) / base.features().meanAbsBendRad(joint) - 1;
    }

    /** Relative difference of the mean |bend| averaged over all joints. */
    public double meanBend() {
        return mean(other.meanAbsBendRad()) / mean(base.meanAbsBendRad()) - 1;
    }

    /** The joint (1-based) with the largest |{@link #bend}|. */
    public int worstJoint() {
        int worst = 1;
        for (int j = 2; j <= joints(); j++) {
            if (Math.abs(bend(j)) > Math.abs(bend(worst))) {
                worst = j;
            }
        }
        return worst;
    }

    /** Mean over joints of |{@link #bend}|. */
    public double meanAbsBend() {
        double s = 0;
        for (int j = 1; j <= joints(); j++) {
            s += Math.abs(bend(j)) / joints();
        }
        return s;
    }

    /** Pearson correlation of the two mean-|bend| profiles (J1 … J(N−1)). */
    public double correlation() {
        return correlation(base.meanAbsBendRad(), other.meanAbsBendRad());
    }

    /** The differences on one line, per joint in whole per cent. */
    public String line() {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "speed %+.1f %%  amplitude %+.1f %%  mean bend %+.1f %%  max |bend| %.1f %% (J%d)  mean |bend| %.2f %%"
                        + "  correlation %.3f%n  bend %% J1…:",
                100 * speed(), 100 * amplitude(), 100 * meanBend(), 100 * Math.abs(bend(worstJoint())), worstJoint(),
                100 * meanAbsBend(), correlation()));
        for (int j = 1; j <= joints(); j++) {
            b.append(String.format(Locale.ROOT, " %+.0f", 100 * bend(j)));
        }
        return b.toString();
    }

    private int joints() {
        return base.features().jointCount();
    }

    private static double mean(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x / v.length;
        }
        return s;
    }

    /**
     * Asserts the convergence criteria of docs/PHYSICS.md: speed within {@code speedTolerance},
     * amplitude and every joint's mean |bend| within {@code shapeTolerance} (relative).
     */
    public void assertWithin(String what, double speedTolerance, double shapeTolerance) {
        org.junit.jupiter.api.Assertions.assertTrue(Math.abs(speed()) < speedTolerance,
                String.format(Locale.ROOT, "%s: speed differs by %+.2f %%", what, 100 * speed()));
        org.junit.jupiter.api.Assertions.assertEquals(0, amplitude(), shapeTolerance, what + ": relative amplitude difference");
        for (int j = 1; j <= joints(); j++) {
            org.junit.jupiter.api.Assertions.assertEquals(0, bend(j), shapeTolerance,
                    what + ": relative mean |bend| difference at J" + j);
        }
    }

    /** Pearson correlation of two equally long series. */
    static double correlation(double[] a, double[] b) {
        double ma = mean(a);
        double mb = mean(b);
        double sab = 0;
        double saa = 0;
        double sbb = 0;
        for (int i = 0; i < a.length; i++) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        return sab / Math.sqrt(saa * sbb);
    }
}
