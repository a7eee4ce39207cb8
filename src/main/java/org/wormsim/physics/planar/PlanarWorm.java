package org.wormsim.physics.planar;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Friction;
import org.wormsim.model.LyingPose;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;
import org.wormsim.physics.PostureServo;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.physics.StateBounds;
import org.wormsim.physics.WormPhysics;

/**
 * The fast planar engine ({@code Engine.PLANAR}): the docs/MODEL.md §1–3 worm restricted to the agar plane,
 * pure Java, no ode4j. 25 rigid boxes (Table 1 sizes and masses, inertia m(l² + 4r²)/12 about the
 * vertical) joined by 24 pin joints that bend D/V only, in reduced coordinates (centre and heading
 * of S1, then the 24 bends), so the joints are exact. Each step is one backward-Euler step solved
 * exactly as a convex minimisation ({@link PlanarStepSolver}) with the docs/MODEL.md §2 torques
 * ({@link PlanarJointLaw}) and the medium's resistance (docs/MODEL.md §3): the agar as a viscous
 * film (anisotropic drag along and across each segment, the default), the original's box–plane
 * Coulomb friction (4 bottom corners, N = mg/4 each, μ_ax along the segment axis and μ_lat across
 * it bounded independently), or a fluid's resistive-force drag.
 *
 * <p>Restriction: the L/R component of the muscle torque is dropped. With the CPG the left and
 * right cells of a side are co-activated and it cancels exactly; any activation with a non-zero
 * L/R drive at some joint is rejected with {@link IllegalArgumentException}.
 *
 * <p>Conventions: φ_i is the angle of segment i's body x axis (head → tail) from the world x
 * axis, counter-clockwise seen from above (+z); the D/V bend is θ_k = φ_{k+1} − φ_k, the
 * posterior segment's rotation relative to the anterior one about +z (OdeWorm's −angle1 of its
 * universal joint, whose axis 1 is S_k's z), so a positive D/V torque (−τ ẑ on S_k, +τ ẑ on
 * S_{k+1}) increases θ_k. The worm starts straight along the world x axis, head toward +x, its
 * length centred on the origin. Heights match OdeWorm's resting boxes: a segment's centre is at
 * z = r_i; the head and tail tips (face centres) at r_1 and r_N; joint k at (r_k + r_{k+1})/2.
 */
public final class PlanarWorm implements WormPhysics {
    /** σ in θ_k = σ(φ_k − φ_{k+1}): −1, the posterior segment's rotation relative to the anterior one (as OdeWorm). */
    static final double SIGMA = -1;
    private static final double UM = 1e-6;
    /** Most solver sub-steps per physics step ({@link PlanarJointLaw#convexSubSteps}); more is refused as a setting. */
    public static final int MAX_SUB_STEPS = 1000;

    /** Halvings of an unconverged sub-step before the run is stopped. */
    static final int MAX_SPLITS = 4;

    private final int n;
    /** The physics step, s, and the solver's sub-step h/m ({@link PlanarJointLaw#convexSubSteps}). */
    private final double h;
    private final double hSub;
    private final int subSteps;
    private final double[] halfLen;
    private final double[] radius;
    private final double[] mass;
    private final double[] inertia;
    private final double[] normal;
    private final double muAx;
    private final double muLat;
    /** Viscous film or fluid: drag coefficients per unit length, N·s/m²; Coulomb law: {@code viscous} false. */
    private final boolean viscous;
    private final double cAx;
    private final double cLat;
    private final boolean fitted;
    private final JointTorqueModel torques;
    private final PlanarStepSolver solver;

    /** Reduced coordinates q = (x, y of S1's centre, φ_1, θ_1 … θ_{N−1}), m and rad; the last step's, and a work copy. */
    private final double[] q;
    private final double[] rate;
    /** Per segment (ω, v_x, v_y of the centre) at the end of the last step, and of the one before. */
    private final double[] vel;
    private final double[] phi;
    private final double[] ex;
    private final double[] ey;
    private final double[] cx;
    private final double[] cy;
    private final double[] jx;
    private final double[] jy;
    private final PlanarDrive drive;
    /** A replay's servo ({@link #stepPosed}): stiffness, and the bends at the start and end of the current step. */
    private final double servoK;
    private final double[] servoFrom;
    private final double[] servoTo;
    private boolean posed;
    private long steps;
    private long newtonIterations;
    private long unconvergedSteps;
    private long unconvergedSolves;
    private boolean closed;

    /** A planar worm with the {@link PlanarOptions#DEFAULT} solver settings. */
    public PlanarWorm(WormConfig config) {
        this(config, PlanarOptions.DEFAULT);
    }

    public PlanarWorm(WormConfig config, PlanarOptions options) {
        this(config, options, null);
    }

    /**
     * A planar worm whose segment i's corners carry {@code loadFactor[i]}·m_i g/4 instead of m_i g/4
     * (null = the flat support): a hook for measuring how sensitive the gait is to the support loads.
     */
    PlanarWorm(WormConfig config, PlanarOptions options, double[] loadFactor) {
        Body body = config.body();
        n = body.segmentCount();
        h = config.numerics().stepS();
        Friction fr = config.environment().friction();
        muAx = fr.axial();
        muLat = fr.lateral();
        viscous = config.environment().viscousDrag();
        cAx = config.environment().axialDragNsPerM2(config.body());
        cLat = config.environment().lateralDragNsPerM2(config.body());
        fitted = options.fittedDamping();
        double g = config.environment().gravityMPerS2();
        halfLen = new double[n];
        radius = new double[n];
        mass = new double[n];
        inertia = new double[n];
        normal = new double[n];
        for (int i = 0; i < n; i++) {
            double l = body.segment(i).lengthUm() * UM;
            double r = body.segment(i).radiusUm() * UM;
            halfLen[i] = l / 2;
            radius[i] = r;
            mass[i] = body.segmentMassKg(i);
            inertia[i] = mass[i] * (l * l + 4 * r * r) / 12;
            normal[i] = mass[i] * g / 4 * (loadFactor == null ? 1 : loadFactor[i]);
        }
        torques = new JointTorqueModel(config.muscles());
        PlanarJointLaw law = new PlanarJointLaw(torques);
        subSteps = law.convexSubSteps(h, options.fittedDamping(), config.muscles().muscleAngleDeg());
        hSub = h / subSteps;
        solver = new PlanarStepSolver(n, hSub, options.frictionSmoothingUmPerS() * UM,
                options.maxNewtonIterations(), law);
        q = new double[n + 2];
        rate = new double[n - 1];
        drive = new PlanarDrive(torques, n - 1);
        servoK = PostureServo.stiffnessNmPerRad(config.muscles(), hSub);
        servoFrom = new double[n - 1];
        servoTo = new double[n - 1];
        vel = new double[3 * n];
        phi = new double[n];
        ex = new double[n];
        ey = new double[n];
        cx = new double[n];
        cy = new double[n];
        jx = new double[n - 1];
        jy = new double[n - 1];
        q[0] = body.lengthUm() * UM / 2 - halfLen[0];
        q[2] = Math.PI;
        kinematics(q);
    }

    /**
     * One step, backward Euler: the joint angles and the heading advance by h times their rates
     * from u, the minimiser of the step's convex problem, and the chain is placed so that the
     * mid-body segment's centre (the solver's reference point) moves by h times its velocity.
     * Anchoring the translation at mid-body rather than at the head makes the position error of a
     * rotating chain, ½(ωh)² times the distance from the anchor, symmetric about the body's middle
     * instead of a drift toward the head: it cancels in the centroid to first order (docs/PHYSICS.md
     * §8.2).
     */
    @Override
    public void step(MuscleActivations activations) {
        if (closed) {
            throw new IllegalStateException("planar worm is closed");
        }
        drive.set(activations);
        posed = false;
        advance();
    }

    /**
     * One step with the muscles relaxed and every bend driven by the {@link PostureServo} along the
     * straight line from its value now to {@code bendsRad} at the step's end.
     */
    @Override
    public void stepPosed(double[] bendsRad) {
        if (closed) {
            throw new IllegalStateException("planar worm is closed");
        }
        if (bendsRad.length != n - 1) {
            throw new IllegalArgumentException("bends for " + bendsRad.length + " joints, worm has " + (n - 1));
        }
        drive.set(MuscleActivations.relaxed(n - 1));
        System.arraycopy(q, 3, servoFrom, 0, n - 1);
        System.arraycopy(bendsRad, 0, servoTo, 0, n - 1);
        posed = true;
        advance();
    }

    /** Lays the body at rest in {@code pose}: S1's centre half a segment from the head tip along φ_0. */
    @Override
    public void place(LyingPose pose) {
        double[] b = pose.bendsRad();
        if (steps > 0 || b.length != n - 1) {
            throw new IllegalArgumentException("a pose of " + (n - 1) + " bends is placed before the first step");
        }
        q[2] = pose.firstSegmentRad();
        System.arraycopy(b, 0, q, 3, n - 1);
        q[0] = pose.headXUm() * UM + halfLen[0] * Math.cos(q[2]);
        q[1] = pose.headYUm() * UM + halfLen[0] * Math.sin(q[2]);
        java.util.Arrays.fill(vel, 0);
        java.util.Arrays.fill(rate, 0);
        kinematics(q);
    }

    private void advance() {
        long before = unconvergedSolves;
        for (int sub = 0; sub < subSteps; sub++) {
            subStep(steps * h + sub * hSub, hSub, 0);
        }
        if (unconvergedSolves > before) {
            unconvergedSteps++;
        }
        steps++;
    }

    /** Solver sub-steps per physics step (1 unless {@link PlanarJointLaw#convexSubSteps} asks for more). */
    @Override
    public int subStepsPerStep() {
        return subSteps;
    }

    /**
     * Advances by {@code hBase} from time {@code t0}. A solve that does not converge within the
     * Newton cap is never accepted: the sub-step is split into two halves, at
     * most {@value #MAX_SPLITS} times, and the run stops with a {@link SimulationFailure} if even
     * that does not converge.
     */
    private void subStep(double t0, double hBase, int depth) {
        double hs = hBase;
        int ref = n / 2;
        double rx = cx[ref];
        double ry = cy[ref];
        solver.setStep(hs);
        for (int i = 0; i < n; i++) {
            double x = cx[i] - rx;
            double y = cy[i] - ry;
            if (viscous) {
                solver.setBodyViscous(i, x, y, ex[i], ey[i], halfLen[i], mass[i], inertia[i], cAx, cLat);
            } else {
                solver.setBody(i, x, y, ex[i], ey[i], halfLen[i], radius[i], mass[i],
                        inertia[i], normal[i], muAx, muLat);
            }
            double w = vel[3 * i];
            solver.setPreviousTwist(i, w, vel[3 * i + 1] + w * y, vel[3 * i + 2] - w * x);
        }
        for (int k = 0; k < n - 1; k++) {
            double th = q[3 + k];
            solver.setJoint(k, jx[k] - rx, jy[k] - ry, SIGMA, th, drive.drive(k, rate[k]), drive.damping(k, th, rate[k]),
                    fitted);
            double at = (t0 + hs - steps * h) / h;
            solver.setServo(k, posed ? servoK : 0, servoFrom[k] + at * (servoTo[k] - servoFrom[k]));
        }
        double x0 = cx[0] - rx;
        double y0 = cy[0] - ry;
        if (!solver.solve(vel[0], vel[1] + vel[0] * y0, vel[2] - vel[0] * x0, rate)) {
            throw new SimulationFailure(t0, "singular step system (check friction and masses)");
        }
        newtonIterations += solver.lastIterations();
        if (!solver.lastConverged()) {
            if (depth >= MAX_SPLITS) {
                throw new SimulationFailure(t0, String.format(java.util.Locale.ROOT,
                        "the implicit step did not converge in %d Newton iterations, even split to %.3g ms",
                        solver.lastIterations(), hBase * 1e3));
            }
            unconvergedSolves++;
            subStep(t0, hBase / 2, depth + 1);
            subStep(t0 + hBase / 2, hBase / 2, depth + 1);
            return;
        }
        for (int i = 0; i < n; i++) {
            double w = solver.twist(i, 0);
            vel[3 * i] = w;
            vel[3 * i + 1] = solver.twist(i, 1) - w * (cy[i] - ry);
            vel[3 * i + 2] = solver.twist(i, 2) + w * (cx[i] - rx);
        }
        double targetX = rx + hs * vel[3 * ref + 1];
        double targetY = ry + hs * vel[3 * ref + 2];
        q[2] += hs * vel[0];
        for (int k = 0; k < n - 1; k++) {
            rate[k] = solver.rate(k);
            q[3 + k] += hs * rate[k];
        }
        kinematics(q);
        translate(targetX - cx[ref], targetY - cy[ref]);
        validate(t0 + hBase);
    }

    /** Gives every segment the velocity (vx, vy) in m/s and no rotation (tests of the drag in this package). */
    void setRigidVelocity(double vxMPerS, double vyMPerS) {
        for (int i = 0; i < n; i++) {
            vel[3 * i] = 0;
            vel[3 * i + 1] = vxMPerS;
            vel[3 * i + 2] = vyMPerS;
        }
    }

    /** Checks the state at time {@code t} (geometry already updated) against {@link StateBounds}. */
    private void validate(double t) {
        for (int k = 0; k < n - 1; k++) {
            StateBounds.checkBend(t, k, "D/V", q[3 + k], rate[k]);
        }
        if (!Double.isFinite(q[2])) {
            throw new SimulationFailure(t, "segment S1 heading is not finite");
        }
        for (int i = 0; i < n; i++) {
            StateBounds.checkSegment(t, i, cx[i], cy[i], vel[3 * i + 1], vel[3 * i + 2]);
        }
    }

    /** Moves the whole body by (dx, dy) m: S1's centre in q, the centres and the joint pivots. */
    private void translate(double dx, double dy) {
        q[0] += dx;
        q[1] += dy;
        for (int i = 0; i < n; i++) {
            cx[i] += dx;
            cy[i] += dy;
        }
        for (int k = 0; k < n - 1; k++) {
            jx[k] += dx;
            jy[k] += dy;
        }
    }

    /** Segment headings, axes, centres and joint pivots from reduced coordinates {@code c}. */
    private void kinematics(double[] c) {
        phi[0] = c[2];
        cx[0] = c[0];
        cy[0] = c[1];
        ex[0] = Math.cos(phi[0]);
        ey[0] = Math.sin(phi[0]);
        for (int i = 0; i < n - 1; i++) {
            jx[i] = cx[i] + halfLen[i] * ex[i];
            jy[i] = cy[i] + halfLen[i] * ey[i];
            phi[i + 1] = phi[i] - SIGMA * c[3 + i];
            ex[i + 1] = Math.cos(phi[i + 1]);
            ey[i + 1] = Math.sin(phi[i + 1]);
            cx[i + 1] = jx[i] + halfLen[i + 1] * ex[i + 1];
            cy[i + 1] = jy[i] + halfLen[i + 1] * ey[i + 1];
        }
    }

    @Override
    public double timeS() {
        return steps * h;
    }

    @Override
    public BodyState snapshot() {
        return PlanarSnapshot.of(timeS(), q, rate, phi, cx, cy, ex, ey, jx, jy, halfLen, radius);
    }

    /** Mean Newton iterations per step so far (diagnostics). */
    public double meanNewtonIterations() {
        return steps == 0 ? 0 : (double) newtonIterations / steps;
    }

    /** Mean exact line searches per step so far (diagnostics). */
    public double meanLineSearches() {
        return steps == 0 ? 0 : (double) solver.searches() / steps;
    }

    /**
     * Solves that hit the Newton iteration cap before their pattern settled; each was redone as two
     * half steps (diagnostics: none of them was accepted).
     */
    @Override
    public long unconvergedSteps() {
        return unconvergedSteps;
    }

    @Override
    public void close() {
        closed = true;
    }
}
