package org.wormsim.render;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.WormPhysics;

/**
 * Test double of the physics: a kinematic travelling bend wave on the default body, gliding at a
 * set speed along −x (head first), segments lying flat on the agar. Deterministic; ignores the
 * activations. Amplitude 0 gives the straight worm at rest.
 */
final class WavePhysics implements WormPhysics {
    private final Body body;
    private final double amplitudeRad;
    private final double frequencyHz;
    private final double wavelengthBodies;
    private final double speedUmPerS;
    private final double stepS;
    private long steps;

    WavePhysics(Body body, double amplitudeRad, double frequencyHz, double wavelengthBodies,
            double speedUmPerS, double stepS) {
        this.body = body;
        this.amplitudeRad = amplitudeRad;
        this.frequencyHz = frequencyHz;
        this.wavelengthBodies = wavelengthBodies;
        this.speedUmPerS = speedUmPerS;
        this.stepS = stepS;
    }

    /** The straight worm at rest. */
    static WavePhysics atRest(Body body) {
        return new WavePhysics(body, 0, 0, 1, 0, 0.01);
    }

    @Override
    public void step(MuscleActivations activations) {
        steps++;
    }

    @Override
    public double timeS() {
        return steps * stepS;
    }

    @Override
    public BodyState snapshot() {
        return at(timeS());
    }

    /** The body at time {@code t}. */
    BodyState at(double t) {
        int n = body.segmentCount();
        double len = body.lengthUm();
        double[] angles = new double[2 * (n - 1)];
        double[] rates = new double[2 * (n - 1)];
        double[] heading = new double[n];
        for (int k = 0; k < n - 1; k++) {
            double s = body.jointPositionUm(k) / len;
            double phase = 2 * Math.PI * (s / wavelengthBodies - frequencyHz * t);
            angles[2 * k] = amplitudeRad * Math.sin(phase);
            rates[2 * k] = -2 * Math.PI * frequencyHz * amplitudeRad * Math.cos(phase);
            heading[k + 1] = heading[k] + angles[2 * k];
        }
        double mean = 0;
        for (double h : heading) {
            mean += h / n;
        }
        double[] pts = new double[3 * (n + 1)];
        double x = 0;
        double y = 0;
        for (int i = 0; i < n; i++) {
            heading[i] -= mean;
            x += body.segment(i).lengthUm() * Math.cos(heading[i]);
            y += body.segment(i).lengthUm() * Math.sin(heading[i]);
            pts[3 * (i + 1)] = x;
            pts[3 * (i + 1) + 1] = y;
        }
        double cx = 0;
        double cy = 0;
        for (int i = 0; i <= n; i++) {
            cx += pts[3 * i] / (n + 1);
            cy += pts[3 * i + 1] / (n + 1);
        }
        double[] poses = new double[7 * n];
        for (int i = 0; i <= n; i++) {
            pts[3 * i] += -cx - speedUmPerS * t;
            pts[3 * i + 1] += -cy;
            pts[3 * i + 2] = body.segment(Math.min(i, n - 1)).radiusUm();
        }
        for (int i = 0; i < n; i++) {
            poses[7 * i] = (pts[3 * i] + pts[3 * i + 3]) / 2;
            poses[7 * i + 1] = (pts[3 * i + 1] + pts[3 * i + 4]) / 2;
            poses[7 * i + 2] = body.segment(i).radiusUm();
            poses[7 * i + 3] = Math.cos(heading[i] / 2);
            poses[7 * i + 6] = Math.sin(heading[i] / 2);
        }
        return new BodyState(t, pts, poses, angles, rates);
    }

    @Override
    public void close() {
    }
}
