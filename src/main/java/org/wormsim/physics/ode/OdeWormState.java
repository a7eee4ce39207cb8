package org.wormsim.physics.ode;

import java.util.Locale;
import org.ode4j.math.DQuaternionC;
import org.ode4j.math.DVector3;
import org.ode4j.math.DVector3C;
import org.ode4j.ode.DBody;
import org.ode4j.ode.DUniversalJoint;
import org.wormsim.model.BodyState;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.physics.StateBounds;

/**
 * Reads the ODE world back in user units (µm, s, rad) and checks it after every step.
 * <p>
 * Snapshot ({@link BodyState}): points = head tip (centre of S1's front face), the 24 joint anchors
 * (the midpoint of the two bodies' anchor points), tail tip (centre of S25's back face); poses =
 * centre and body → world quaternion of each box; D/V and L/R joint angles and rates with the signs
 * of {@link JointDrive}.
 * <p>
 * Validation (cheap, every step), failing with a {@link SimulationFailure} naming the part: any
 * non-finite position, orientation or velocity; anything outside {@link StateBounds} (speed, distance
 * from the start, bends within ±π); a joint whose two anchor points are more than 5%
 * (by default) of the shorter adjacent segment apart; a segment centre below the agar surface (sunk
 * through it) or more than a body length above it. Lifting, pitching and rolling are not failures:
 * whatever the muscles can do to the body is simulated.
 */
final class OdeWormState {

    private final OdeWormBody worm;
    private final DVector3 a1 = new DVector3();
    private final DVector3 a2 = new DVector3();
    private final double[] shorter;
    private final double gapFraction;
    private final double bodyLength;
    private double worstGap;

    OdeWormState(OdeWormBody worm, double gapFraction) {
        this.worm = worm;
        this.gapFraction = gapFraction;
        int n = worm.segmentCount();
        double length = 0;
        for (int i = 0; i < n; i++) {
            length += 2 * worm.halfLength[i];
        }
        bodyLength = length;
        shorter = new double[n - 1];
        for (int k = 0; k < n - 1; k++) {
            shorter[k] = 2 * Math.min(worm.halfLength[k], worm.halfLength[k + 1]);
        }
    }

    /** Largest joint gap seen so far, as a fraction of the shorter adjacent segment. */
    double worstGapFraction() {
        return worstGap;
    }

    /** Largest joint gap now, as a fraction of the shorter adjacent segment. */
    double gapFractionNow() {
        double worst = 0;
        for (int k = 0; k < worm.joints.length; k++) {
            worm.joints[k].getAnchor(a1);
            worm.joints[k].getAnchor2(a2);
            worst = Math.max(worst, a1.distance(a2) / shorter[k]);
        }
        return worst;
    }

    BodyState snapshot(double timeS) {
        int n = worm.segmentCount();
        double[] points = new double[3 * (n + 1)];
        double[] poses = new double[7 * n];
        double[] angles = new double[2 * (n - 1)];
        double[] rates = new double[2 * (n - 1)];
        DVector3 p = new DVector3();
        worm.bodies[0].getRelPointPos(-worm.halfLength[0], 0, 0, p);
        put(points, 0, p);
        for (int k = 0; k < n - 1; k++) {
            DUniversalJoint j = worm.joints[k];
            j.getAnchor(a1);
            j.getAnchor2(a2);
            p.set(a1).add(a2).scale(0.5);
            put(points, k + 1, p);
            angles[2 * k] = JointDrive.SIGN_DV * j.getAngle1();
            angles[2 * k + 1] = JointDrive.SIGN_LR * j.getAngle2();
            rates[2 * k] = OdeUnits.ratePerSecond(JointDrive.SIGN_DV * j.getAngle1Rate());
            rates[2 * k + 1] = OdeUnits.ratePerSecond(JointDrive.SIGN_LR * j.getAngle2Rate());
        }
        worm.bodies[n - 1].getRelPointPos(worm.halfLength[n - 1], 0, 0, p);
        put(points, n, p);
        for (int i = 0; i < n; i++) {
            DBody b = worm.bodies[i];
            DVector3C c = b.getPosition();
            DQuaternionC q = b.getQuaternion();
            poses[7 * i] = OdeUnits.toUm(c.get0());
            poses[7 * i + 1] = OdeUnits.toUm(c.get1());
            poses[7 * i + 2] = OdeUnits.toUm(c.get2());
            poses[7 * i + 3] = q.get0();
            poses[7 * i + 4] = q.get1();
            poses[7 * i + 5] = q.get2();
            poses[7 * i + 6] = q.get3();
        }
        return new BodyState(timeS, points, poses, angles, rates);
    }

    private static void put(double[] points, int i, DVector3C p) {
        points[3 * i] = OdeUnits.toUm(p.get0());
        points[3 * i + 1] = OdeUnits.toUm(p.get1());
        points[3 * i + 2] = OdeUnits.toUm(p.get2());
    }

    /** Throws if the state has gone wrong (see class comment). */
    void validate(double timeS) {
        int n = worm.segmentCount();
        for (int i = 0; i < n; i++) {
            DBody b = worm.bodies[i];
            DVector3C c = b.getPosition();
            DQuaternionC q = b.getQuaternion();
            DVector3C v = b.getLinearVel();
            DVector3C w = b.getAngularVel();
            if (!finite(c.get0(), c.get1(), c.get2()) || !finite(q.get0(), q.get1(), q.get2()) || !finite(q.get3(), 0, 0)
                    || !finite(v.get0(), v.get1(), v.get2()) || !finite(w.get0(), w.get1(), w.get2())) {
                throw new SimulationFailure(timeS, "segment S" + (i + 1) + " has a non-finite position, orientation or velocity");
            }
            double toMps = OdeUnits.toUm(1) * 1e-6 / OdeUnits.toSeconds(1);
            StateBounds.checkSegment(timeS, i, OdeUnits.toUm(c.get0()) * 1e-6,
                    OdeUnits.toUm(c.get1()) * 1e-6, v.get0() * toMps, v.get1() * toMps);
            if (c.get2() < 0) {
                throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                        "segment S%d sank into the agar: centre at z = %.2f µm (resting height %.2f µm)", i + 1,
                        OdeUnits.toUm(c.get2()), OdeUnits.toUm(worm.radius[i])));
            }
            if (c.get2() > bodyLength) {
                throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                        "segment S%d left the agar: centre at z = %.0f µm, more than a body length up", i + 1,
                        OdeUnits.toUm(c.get2())));
            }
        }
        for (int k = 0; k < n - 1; k++) {
            DUniversalJoint j = worm.joints[k];
            j.getAnchor(a1);
            j.getAnchor2(a2);
            StateBounds.checkBend(timeS, k, "D/V", JointDrive.SIGN_DV * j.getAngle1(), j.getAngle1Rate());
            StateBounds.checkBend(timeS, k, "L/R", JointDrive.SIGN_LR * j.getAngle2(), j.getAngle2Rate());
            double gap = a1.distance(a2);
            worstGap = Math.max(worstGap, gap / shorter[k]);
            if (!(gap <= gapFraction * shorter[k])) {
                throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                        "joint J%d pulled apart by %.3g µm (limit %.3g µm)", k + 1, OdeUnits.toUm(gap),
                        OdeUnits.toUm(gapFraction * shorter[k])));
            }
        }
    }

    private static boolean finite(double a, double b, double c) {
        return Double.isFinite(a) && Double.isFinite(b) && Double.isFinite(c);
    }
}
