package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.ode4j.math.DMatrix3;
import org.ode4j.math.DVector3;
import org.ode4j.ode.DBody;
import org.ode4j.ode.OdeMath;
import org.wormsim.control.CpgController;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;

/**
 * What the 3D engine shows and the planar one cannot (docs/PHYSICS.md §5): lifting by L/R muscles,
 * the film's adhesion holding the body down, circling under a steady D/V bias, and a roll that
 * decays. Each expected value is derived in the test from the model's parameters, not read from a
 * run.
 */
class Ode3dBehaviourTest {
    /** First lifting joint (1-based): the muscles of J20…J24 lift the posterior S21…S25. */
    private static final int LIFT_FROM = 20;
    private static final int JOINTS = 24;
    /** The circle runs' path is sampled every 100 ms, whatever the step. */
    private static final double SAMPLE_S = 0.1;

    private static WormConfig withoutAdhesion() {
        WormConfig c = OdeReference.config();
        return c.withEnvironment(c.environment().withFilm(c.environment().film().withAdhesion(0)));
    }

    /** The CPG's activations on J1…J19; on J20…J24 only the two right cells, at {@code lift} (no D/V drive). */
    private static MuscleActivations lifted(MuscleActivations cpg, double lift) {
        double[] v = new double[JOINTS * 4];
        for (int k = 0; k < JOINTS; k++) {
            for (Muscle m : Muscle.values()) {
                v[4 * k + m.ordinal()] = k + 1 >= LIFT_FROM ? (m.lrSign() > 0 ? lift : 0) : cpg.get(k, m);
            }
        }
        return MuscleActivations.of(v);
    }

    /** What a lift run showed over its last seconds. */
    private record LiftRun(double meanTailTipZUm, double forwardUmPerS) {
    }

    /** Runs 12 s; the lift (right cells of J20…J24 at {@code lift}) from 4 s on; measures from 6 s. */
    private static LiftRun runLift(WormConfig c, double lift) {
        CpgController cpg = new CpgController(c.cpg());
        try (OdeWorm w = new OdeWorm(c)) {
            long steps = Math.round(12 / c.numerics().stepS());
            double zSum = 0;
            int zn = 0;
            double[] start = null;
            double[] end = null;
            for (long s = 0; s < steps; s++) {
                double t = w.timeS();
                MuscleActivations a = cpg.update(t, null);
                w.step(t >= 4 ? lifted(a, lift) : a);
                if (w.timeS() >= 6) {
                    BodyState b = w.snapshot();
                    zSum += b.point(JOINTS + 1, 2);
                    zn++;
                    double[] centroid = centroid(b);
                    if (start == null) {
                        start = centroid;
                    }
                    end = centroid;
                }
            }
            return new LiftRun(zSum / zn, Math.hypot(end[0] - start[0], end[1] - start[1]) / 6);
        }
    }

    private static double[] centroid(BodyState b) {
        double x = 0;
        double y = 0;
        for (int i = 0; i <= JOINTS + 1; i++) {
            x += b.point(i, 0) / (JOINTS + 2);
            y += b.point(i, 1) / (JOINTS + 2);
        }
        return new double[] {x, y};
    }

    /**
     * The lifted tail's shape from statics: at each lifting joint k the L/R elastic torque of the
     * model (muscle + cuticle + pressure, {@link JointTorqueModel}, D/V bend 0) balances the weight of
     * everything behind it times its horizontal lever; solved by fixed-point iteration over the
     * shape, each joint's angle by bisection (the torque falls with the angle). Returns the tail
     * tip's height above the agar, µm: the height of J20's anchor plus the rise of S21…S25, each the
     * segment's vector from its front anchor to its back anchor (length l, resting drop between the
     * anchor heights, which follow the tapering radius) pitched by the accumulated angle. The
     * anterior body is taken as flat.
     */
    private static double predictedTailTipZUm(WormConfig c, double lift) {
        Body body = c.body();
        JointTorqueModel tm = new JointTorqueModel(c.muscles());
        MuscleActivations a = lifted(MuscleActivations.relaxed(JOINTS), lift);
        int first = LIFT_FROM - 1;
        double g = c.environment().gravityMPerS2();
        double[] theta = new double[JOINTS];
        for (int iteration = 0; iteration < 100; iteration++) {
            double[] pitch = new double[body.segmentCount()];
            double acc = 0;
            for (int k = first; k < JOINTS; k++) {
                acc += theta[k];
                pitch[k + 1] = acc;
            }
            for (int k = first; k < JOINTS; k++) {
                double moment = 0;
                double x = 0;
                for (int i = k + 1; i < body.segmentCount(); i++) {
                    double l = body.segment(i).lengthUm() * 1e-6;
                    moment += body.segmentMassKg(i) * g * (x + l / 2 * Math.cos(pitch[i]));
                    x += l * Math.cos(pitch[i]);
                }
                double lo = 0;
                double hi = Math.PI / 2;
                for (int b = 0; b < 60; b++) {
                    double mid = (lo + hi) / 2;
                    if (tm.elastic(a, k, 0, mid).lr() > moment) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                theta[k] = lo;
            }
        }
        double z = anchorHeightUm(body, first);
        double acc = 0;
        for (int k = first; k < JOINTS; k++) {
            acc += theta[k];
            double drop = anchorHeightUm(body, k + 1) - anchorHeightUm(body, k);
            z += body.segment(k + 1).lengthUm() * Math.sin(acc) + drop * Math.cos(acc);
        }
        return z;
    }

    /**
     * Resting height of joint k's anchor (0-based; the mean of the two segments' half-widths), or of
     * the tail tip (the last segment's half-width) for k = 24.
     */
    private static double anchorHeightUm(Body body, int k) {
        return k < JOINTS ? (body.segment(k).radiusUm() + body.segment(k + 1).radiusUm()) / 2
                : body.segment(JOINTS).radiusUm();
    }

    /**
     * Without the film's adhesion (the body rests by its weight, as in the original model), full
     * right-cell drive at J20…J24 lifts the tail to the height the statics predict (within 15 %: the
     * chain's boxes are not quite segments of a line, and S20 tips a little under the lifted tail's
     * weight), and the worm keeps crawling on the rest of its body at at least half its speed.
     */
    @Test
    void rightMusclesLiftThePosteriorBodyAndTheWormKeepsCrawling() {
        WormConfig c = withoutAdhesion();
        double predicted = predictedTailTipZUm(c, 1);
        double rest = c.body().segment(JOINTS).radiusUm();
        LiftRun flat = runLift(c, 0);
        LiftRun lifted = runLift(c, 1);
        System.out.printf(Locale.ROOT, "lift: tail tip %.1f µm (predicted %.1f, resting %.1f); speed %.1f vs %.1f µm/s%n",
                lifted.meanTailTipZUm(), predicted, rest, lifted.forwardUmPerS(), flat.forwardUmPerS());
        assertTrue(predicted > rest + 50, "the statics predict a lift: " + predicted);
        assertEquals(predicted, lifted.meanTailTipZUm(), 0.15 * predicted, "tail tip height, µm");
        assertTrue(lifted.forwardUmPerS() > 0.5 * flat.forwardUmPerS(),
                "crawls on: " + lifted.forwardUmPerS() + " vs " + flat.forwardUmPerS() + " µm/s");
    }

    /**
     * With the film (the default), the same drive cannot lift the tail: the most a muscle row can
     * pull a point up with, its torque over the shortest lever (a segment length), is less than a
     * tenth of the adhesion the film holds that point with (its half of the segment times adhesionNPerM); the tail
     * tip stays within 1 µm of its resting height.
     */
    @Test
    void theFilmsAdhesionHoldsTheBodyDownAgainstTheSameDrive() {
        WormConfig c = OdeReference.config();
        Body body = c.body();
        double maxTorque = new JointTorqueModel(c.muscles()).elastic(lifted(MuscleActivations.relaxed(JOINTS), 1),
                LIFT_FROM - 1, 0, 0).lr();
        double shortest = Double.MAX_VALUE;
        double weakestHold = Double.MAX_VALUE;
        for (int i = LIFT_FROM; i < body.segmentCount(); i++) {
            double l = body.segment(i).lengthUm() * 1e-6;
            shortest = Math.min(shortest, l);
            weakestHold = Math.min(weakestHold, c.environment().film().adhesionNPerM() * l / 2);
        }
        assertTrue(maxTorque / shortest < 0.1 * weakestHold, "muscle pull " + maxTorque / shortest + " N vs hold "
                + weakestHold + " N");
        LiftRun r = runLift(c, 1);
        assertEquals(body.segment(JOINTS).radiusUm(), r.meanTailTipZUm(), 1, "tail tip height, µm");
    }

    /** Runs the CPG plus a steady ventral bias on every joint for 40 s; returns J12's path and the mean bends. */
    private static double[] circle(WormConfig c, double bias, List<double[]> path) {
        CpgController cpg = new CpgController(c.cpg());
        double[] meanBend = new double[JOINTS];
        int n = 0;
        try (OdeWorm w = new OdeWorm(c)) {
            long steps = Math.round(40 / c.numerics().stepS());
            long every = Math.max(1, Math.round(SAMPLE_S / c.numerics().stepS()));
            for (long s = 0; s < steps; s++) {
                MuscleActivations a = cpg.update(w.timeS(), null);
                double[] v = new double[JOINTS * 4];
                for (int k = 0; k < JOINTS; k++) {
                    for (Muscle m : Muscle.values()) {
                        double x = a.get(k, m) + (m.ventral() == bias > 0 ? Math.abs(bias) : 0);
                        v[4 * k + m.ordinal()] = Math.min(1, x);
                    }
                }
                w.step(MuscleActivations.of(v));
                if (w.timeS() > 10 && s % every == 0) {
                    BodyState b = w.snapshot();
                    path.add(new double[] {b.point(12, 0), b.point(12, 1)});
                    for (int k = 0; k < JOINTS; k++) {
                        meanBend[k] += b.dvAngle(k);
                    }
                    n++;
                }
            }
        }
        for (int k = 0; k < JOINTS; k++) {
            meanBend[k] /= n;
        }
        return meanBend;
    }

    /** Least-squares circle through the points (Kåsa's algebraic fit); returns centre x, y and radius. */
    static double[] fitCircle(List<double[]> p) {
        double[][] m = new double[3][4];
        for (double[] q : p) {
            double[] row = {q[0], q[1], 1};
            double z = q[0] * q[0] + q[1] * q[1];
            for (int i = 0; i < 3; i++) {
                for (int j = 0; j < 3; j++) {
                    m[i][j] += row[i] * row[j];
                }
                m[i][3] += row[i] * z;
            }
        }
        for (int i = 0; i < 3; i++) {
            for (int r = i + 1; r < 3; r++) {
                double f = m[r][i] / m[i][i];
                for (int j = i; j < 4; j++) {
                    m[r][j] -= f * m[i][j];
                }
            }
        }
        double[] s = new double[3];
        for (int i = 2; i >= 0; i--) {
            double v = m[i][3];
            for (int j = i + 1; j < 3; j++) {
                v -= m[i][j] * s[j];
            }
            s[i] = v / m[i][i];
        }
        double cx = s[0] / 2;
        double cy = s[1] / 2;
        return new double[] {cx, cy, Math.sqrt(s[2] + cx * cx + cy * cy)};
    }

    /**
     * A steady ventral bias of 0.2 on every joint makes the worm crawl in a circle toward its ventral
     * side: clockwise seen from above, since the worm lies on its left side (its right muscles lift the
     * tail), which puts the ventral side on the right of its heading. Its radius the track-following
     * model predicts from the body's mean shape: a body that moves along its own curve turns with it,
     * so a mid-body point circles with the radius 1/κ̄ of the mean curvature of the mid-body (J5…J20:
     * mean bend over the arc length between neighbouring joints). Within 20 %: the measured circle is
     * tighter (by 12 % on the planar engine as well) because the bend varies along the body and the
     * undulation is not small. A dorsal bias gives the mirror circle, counter-clockwise, of the same radius.
     */
    @Test
    void aSteadyVentralBiasMakesItCrawlInACircleOfThePredictedRadius() {
        WormConfig c = OdeReference.config();
        double[] arc = new double[c.body().segmentCount() + 1];
        for (int i = 0; i < c.body().segmentCount(); i++) {
            arc[i + 1] = arc[i] + c.body().segment(i).lengthUm();
        }
        List<double[]> ventral = new ArrayList<>();
        double[] bend = circle(c, 0.2, ventral);
        double kappa = 0;
        for (int k = 4; k < 20; k++) {
            kappa += bend[k] / ((arc[k + 2] - arc[k]) / 2) / 16;
        }
        double predicted = 1 / kappa;
        double[] fit = fitCircle(ventral);
        List<double[]> dorsal = new ArrayList<>();
        circle(c, -0.2, dorsal);
        double[] mirror = fitCircle(dorsal);
        double turn = turning(ventral);
        System.out.printf(Locale.ROOT, "circle: radius %.0f µm (predicted %.0f), mirror %.0f µm, turning %.2f rad%n",
                fit[2], predicted, mirror[2], turn);
        assertTrue(kappa > 0, "mean mid-body curvature toward the ventral side: " + kappa);
        assertTrue(turn < -2 * Math.PI, "at least one full clockwise turn: " + turn + " rad");
        assertTrue(turning(dorsal) > 2 * Math.PI, "the dorsal bias turns counter-clockwise");
        assertEquals(predicted, fit[2], 0.20 * predicted, "circle radius, µm");
        assertEquals(fit[2], mirror[2], 0.05 * fit[2], "mirror circle radius, µm");
    }

    /** Total signed turn of the path's direction (chords of half a second), rad (counter-clockwise positive). */
    private static double turning(List<double[]> p) {
        double total = 0;
        int step = (int) Math.round(0.5 / SAMPLE_S);
        for (int i = 2 * step; i < p.size(); i += step) {
            double ax = p.get(i - step)[0] - p.get(i - 2 * step)[0];
            double ay = p.get(i - step)[1] - p.get(i - 2 * step)[1];
            double bx = p.get(i)[0] - p.get(i - step)[0];
            double by = p.get(i)[1] - p.get(i - step)[1];
            total += Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
        }
        return total;
    }

    /** Largest tilt of any segment from lying flat, rad. */
    private static double maxTilt(OdeWorm w, int segments) {
        double worst = 0;
        for (int i = 0; i < segments; i++) {
            double up = w.body(i).getRotation().get(2, 2);
            worst = Math.max(worst, Math.acos(Math.max(-1, Math.min(1, up))));
        }
        return worst;
    }

    /**
     * The resting worm rolled rigidly by 10° about the line under its axis (and raised so no point is
     * in the agar) lies flat again: without adhesion it falls back under its weight about its lower
     * edges, which takes sqrt(16·φ·r/(3g)) ≈ 2 ms for a box of half-width r = 40 µm (a box pivoting on
     * an edge, I = 8mr²/3); with the film's adhesion the support rows bring every raised point down
     * within a step. Either way every box is flat within 0.5° after 50 ms, and the tilt never grows.
     */
    @Test
    void aRollDisturbanceDecays() {
        for (WormConfig c : new WormConfig[] {withoutAdhesion(), OdeReference.config()}) {
            int n = c.body().segmentCount();
            double phi = Math.toRadians(10);
            try (OdeWorm w = new OdeWorm(c)) {
                DMatrix3 rot = new DMatrix3();
                OdeMath.dRFromAxisAndAngle(rot, 1, 0, 0, phi);
                double lift = 0;
                for (int i = 0; i < n; i++) {
                    lift = Math.max(lift, c.body().segment(i).radiusUm() / 100 * Math.sin(phi));
                }
                for (int i = 0; i < n; i++) {
                    DBody b = w.body(i);
                    DVector3 p = new DVector3();
                    OdeMath.dMultiply0_331(p, rot, b.getPosition());
                    p.add(0, 0, lift);
                    DMatrix3 r = new DMatrix3();
                    OdeMath.dMultiply0_333(r, rot, b.getRotation());
                    b.setPosition(p);
                    b.setRotation(r);
                }
                double initial = maxTilt(w, n);
                double worst = 0;
                while (w.timeS() < 0.05) {
                    w.step(MuscleActivations.relaxed(JOINTS));
                    worst = Math.max(worst, maxTilt(w, n));
                }
                double end = maxTilt(w, n);
                String what = "adhesion " + c.environment().film().adhesionNPerM() + " N/m";
                System.out.printf(Locale.ROOT, "roll (%s): %.2f° -> %.3f° after 50 ms (largest %.2f°)%n", what,
                        Math.toDegrees(initial), Math.toDegrees(end), Math.toDegrees(worst));
                assertEquals(10, Math.toDegrees(initial), 0.01, what + ": disturbance applied");
                assertTrue(end < Math.toRadians(0.5), what + ": tilt after 50 ms " + Math.toDegrees(end) + "°");
                assertTrue(worst <= initial + 1e-9, what + ": tilt grew to " + Math.toDegrees(worst) + "°");
            }
        }
    }
}
