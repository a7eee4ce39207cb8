package org.wormsim.render;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.WormPhysics;

/**
 * Test double of the physics (not a physics engine): the worm lying flat on the agar, its shape
 * given by D/V joint angles. In wave mode the angles follow a kinematic travelling wave and the body
 * glides along −x (head first) at a set speed; in driven mode each angle relaxes toward
 * (ventral − dorsal activation) × 0.3 rad with a 50 ms time constant, so the states depend on
 * every step and on the controller. Deterministic.
 */
final class WavePhysics implements WormPhysics {
    private final Body body;
    private final double amplitudeRad;
    private final double frequencyHz;
    private final double wavelengthBodies;
    private final double speedUmPerS;
    private final double stepS;
    private final boolean driven;
    private final double[] angles;
    private final double[] rates;
    private long steps;

    private WavePhysics(Body body, double amplitudeRad, double frequencyHz, double wavelengthBodies,
            double speedUmPerS, double stepS, boolean driven) {
        this.body = body;
        this.amplitudeRad = amplitudeRad;
        this.frequencyHz = frequencyHz;
        this.wavelengthBodies = wavelengthBodies;
        this.speedUmPerS = speedUmPerS;
        this.stepS = stepS;
        this.driven = driven;
        this.angles = new double[body.jointCount()];
        this.rates = new double[body.jointCount()];
    }

    /** A kinematic wave of the given D/V amplitude, frequency and wavelength, gliding at {@code speedUmPerS}. */
    static WavePhysics wave(Body body, double amplitudeRad, double frequencyHz, double wavelengthBodies,
            double speedUmPerS, double stepS) {
        return new WavePhysics(body, amplitudeRad, frequencyHz, wavelengthBodies, speedUmPerS, stepS, false);
    }

    /** The straight worm at rest, centred on the origin along x. */
    static WavePhysics atRest(Body body) {
        return wave(body, 0, 0, 1, 0, 0.01);
    }

    /** Angles driven by the activations (first-order lag), the body held in place. */
    static WavePhysics driven(Body body, double stepS) {
        return new WavePhysics(body, 0, 0, 1, 0, stepS, true);
    }

    @Override
    public void step(MuscleActivations a) {
        if (driven) {
            double h = stepS / 0.05;
            for (int k = 0; k < angles.length; k++) {
                double target = 0.3 * (a.get(k, Muscle.MVL) + a.get(k, Muscle.MVR)
                        - a.get(k, Muscle.MDL) - a.get(k, Muscle.MDR)) / 2;
                double d = h * (target - angles[k]);
                angles[k] += d;
                rates[k] = d / stepS;
            }
        }
        steps++;
    }

    @Override
    public double timeS() {
        return steps * stepS;
    }

    @Override
    public BodyState snapshot() {
        double t = timeS();
        if (!driven) {
            double len = body.lengthUm();
            for (int k = 0; k < angles.length; k++) {
                double phase = 2 * Math.PI * (body.jointPositionUm(k) / len / wavelengthBodies - frequencyHz * t);
                angles[k] = amplitudeRad * Math.sin(phase);
                rates[k] = -2 * Math.PI * frequencyHz * amplitudeRad * Math.cos(phase);
            }
        }
        return shape(t, -speedUmPerS * t);
    }

    private BodyState shape(double t, double offsetX) {
        return FlatPose.of(body, t, angles, rates, offsetX);
    }

    @Override
    public void close() {
    }
}
