package org.wormsim.microscope;

import java.util.SplittableRandom;

/**
 * Slow drift of the plate under the microscope: the field of view's centre moves, relative to the
 * agar, at {@code speedUmPerS} in a seeded direction plus a small slow wobble, as a stage settling
 * or a plate sliding does. {@link #none()} keeps the camera still.
 */
public final class PlateDrift {
    private final double vx;
    private final double vy;
    private final double wobbleUm;
    private final double wobblePeriodS;
    private final double phase;

    private PlateDrift(double speedUmPerS, double wobbleUm, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed ^ 0x5DEECE66DL);
        double dir = rnd.nextDouble(2 * Math.PI);
        this.vx = speedUmPerS * Math.cos(dir);
        this.vy = speedUmPerS * Math.sin(dir);
        this.wobbleUm = wobbleUm;
        this.wobblePeriodS = 20 + 20 * rnd.nextDouble();
        this.phase = rnd.nextDouble(2 * Math.PI);
    }

    /** No drift. */
    public static PlateDrift none() {
        return new PlateDrift(0, 0, 0);
    }

    /** A drift of {@code speedUmPerS} with a wobble of {@code wobbleUm}, direction and phase from the seed. */
    public static PlateDrift of(double speedUmPerS, double wobbleUm, long seed) {
        return new PlateDrift(speedUmPerS, wobbleUm, seed);
    }

    /** Offset of the field of view at time {@code t}, x, µm. */
    public double dxUm(double t) {
        return vx * t + wobbleUm * (Math.sin(2 * Math.PI * t / wobblePeriodS + phase) - Math.sin(phase));
    }

    /** Offset of the field of view at time {@code t}, y, µm. */
    public double dyUm(double t) {
        return vy * t + wobbleUm * (Math.cos(2 * Math.PI * t / wobblePeriodS + phase) - Math.cos(phase));
    }
}
