package org.wormsim.render;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.WormPhysics;

/**
 * Test double of the physics (not a physics engine): the worm lying flat on the agar, its D/V
 * joint angles following a kinematic travelling wave while the body glides along −x (head first)
 * at a set speed. Deterministic; ignores the activations. Amplitude 0 gives the straight worm at
 * rest, centred on the origin.
 */
public final class WavePhysics implements WormPhysics {
    private final Body body;
    private final double amplitudeRad;
    private final double frequencyHz;
    private final double wavelengthBodies;
    private final double speedUmPerS;
    private final double stepS;
    private long steps;

    private WavePhysics(Body body, double amplitudeRad, double frequencyHz, double wavelengthBodies,
            double speedUmPerS, double stepS) {
        this.body = body;
        this.amplitudeRad = amplitudeRad;
        this.frequencyHz = frequencyHz;
        this.wavelengthBodies = wavelengthBodies;
        this.speedUmPerS = speedUmPerS;
        this.stepS = stepS;
    }

    /** A kinematic wave of the given D/V amplitude, frequency and wavelength, gliding at {@code speedUmPerS}. */
    public static WavePhysics wave(Body body, double amplitudeRad, double frequencyHz, double wavelengthBodies,
            double speedUmPerS, double stepS) {
        return new WavePhysics(body, amplitudeRad, frequencyHz, wavelengthBodies, speedUmPerS, stepS);
    }

    /** The straight worm at rest, centred on the origin along x. */
    static WavePhysics atRest(Body body) {
        return wave(body, 0, 0, 1, 0, 0.01);
    }

    @Override
    public void stepPosed(double[] bendsRad) {
        throw new UnsupportedOperationException("this test engine takes activations only");
    }

    @Override
    public void place(org.wormsim.model.LyingPose pose) {
        throw new UnsupportedOperationException("this test engine starts straight");
    }

    @Override
    public void step(MuscleActivations a) {
        steps++;
    }

    @Override
    public double timeS() {
        return steps * stepS;
    }

    @Override
    public BodyState snapshot() {
        double t = timeS();
        int j = body.jointCount();
        double[] angles = new double[j];
        double[] rates = new double[j];
        double len = body.lengthUm();
        for (int k = 0; k < j; k++) {
            double phase = 2 * Math.PI * (body.jointPositionUm(k) / len / wavelengthBodies - frequencyHz * t);
            angles[k] = amplitudeRad * Math.sin(phase);
            rates[k] = -2 * Math.PI * frequencyHz * amplitudeRad * Math.cos(phase);
        }
        return FlatPose.of(body, t, angles, rates, -speedUmPerS * t);
    }

    @Override
    public void close() {
    }
}
