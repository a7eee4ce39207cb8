package org.wormsim.physics.ode;

import org.ode4j.math.DQuaternion;
import org.ode4j.ode.DBody;
import org.ode4j.ode.DMass;
import org.ode4j.ode.DUniversalJoint;
import org.ode4j.ode.DWorld;
import org.ode4j.ode.OdeHelper;
import org.wormsim.model.Body;
import org.wormsim.model.Segment;

/**
 * The ODE world holding the worm's rigid bodies and joints (docs/MODEL.md §1), in {@link OdeUnits}.
 * <ul>
 * <li>Segment i is a box l_i × 2r_i × 2r_i with mass m_i = W·v_i/Σv ({@link Body#segmentMassKg})
 * and the uniform-box inertia.</li>
 * <li>Body frame = {@link org.wormsim.model.BodyState}'s: x along the body head → tail, z up
 * when lying flat, y = z × x across. The worm starts straight along the world x axis, head toward
 * +x, centred at the origin, every box resting on z = 0 (centre at z = r_i), so the body x axis
 * points to world −x and the initial quaternion is a half turn about z.</li>
 * <li>Joint k (between S_k and S_k+1) is a universal joint anchored on the joint's cross-section
 * at the mean of the two centre heights; axis 1 is fixed in S_k along its z (the agar normal: D/V
 * bending), axis 2 fixed in S_k+1 along its y (across the body, in the plane: L/R bending). A
 * universal joint keeps the two axes perpendicular, so there is no twist.</li>
 * </ul>
 * Owns the world; {@link #close()} destroys it.
 */
final class OdeWormBody implements AutoCloseable {
    /** ode4j's global initialisation, done once per JVM by class initialisation (thread-safe). */
    private static final class Init {
        static {
            OdeHelper.initODE2(0);
        }

        static void ensure() {
            // loading the class runs the initialiser exactly once
        }
    }

    final DWorld world;
    final DBody[] bodies;
    final DUniversalJoint[] joints;
    /** Segment half-length l/2 and half-width r, internal units. */
    final double[] halfLength;
    final double[] radius;
    private boolean closed;

    OdeWormBody(Body body, double gravityMPerS2) {
        Init.ensure();
        int n = body.segmentCount();
        world = OdeHelper.createWorld();
        world.setGravity(0, 0, -OdeUnits.accel(gravityMPerS2));
        world.setERP(0.8);
        world.setCFM(1e-6);
        world.setAutoDisableFlag(false);
        bodies = new DBody[n];
        joints = new DUniversalJoint[n - 1];
        halfLength = new double[n];
        radius = new double[n];
        double half = OdeUnits.length(body.lengthUm()) / 2;
        double front = half; // x of the current segment's head-side face
        DQuaternion q = new DQuaternion(0, 0, 0, 1); // body x → world −x, y → −y, z → z
        for (int i = 0; i < n; i++) {
            Segment s = body.segment(i);
            double l = OdeUnits.length(s.lengthUm());
            double r = OdeUnits.length(s.radiusUm());
            halfLength[i] = l / 2;
            radius[i] = r;
            DBody b = OdeHelper.createBody(world);
            DMass m = OdeHelper.createMass();
            m.setBoxTotal(OdeUnits.mass(body.segmentMassKg(i)), l, 2 * r, 2 * r);
            b.setMass(m);
            b.setPosition(front - l / 2, 0, r);
            b.setQuaternion(q);
            bodies[i] = b;
            front -= l;
        }
        double x = half;
        for (int k = 0; k < n - 1; k++) {
            x -= 2 * halfLength[k];
            DUniversalJoint j = OdeHelper.createUniversalJoint(world);
            j.attach(bodies[k], bodies[k + 1]);
            j.setAnchor(x, 0, (radius[k] + radius[k + 1]) / 2);
            j.setAxis1(0, 0, 1);
            j.setAxis2(0, -1, 0);
            joints[k] = j;
        }
    }

    int segmentCount() {
        return bodies.length;
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            world.destroy();
        }
    }

    boolean isClosed() {
        return closed;
    }
}
