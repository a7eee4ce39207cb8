package org.wormsim.physics;

import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Friction;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * The fast planar engine ({@code Engine.PLANAR}): the SPEC §1–3 worm restricted to the agar plane,
 * pure Java, no ode4j. 25 rigid boxes (Table 1 sizes and masses, inertia m(l² + 4r²)/12 about the
 * vertical) joined by 24 pin joints that bend D/V only, in reduced coordinates (centre and heading
 * of S1, then the 24 bends), so the joints are exact. Each step is one backward-Euler step solved
 * exactly as a convex minimisation ({@link PlanarStepSolver}) with the SPEC §2 torques
 * ({@link PlanarJointLaw}) and ODE's box–plane Coulomb friction (4 bottom corners, N = mg/4 each,
 * μ_ax along the segment axis and μ_lat across it bounded independently).
 *
 * <p>Restriction: the L/R component of the muscle torque is dropped. With the CPG the left and
 * right cells of a side are co-activated and it cancels exactly; any activation with a non-zero
 * L/R drive at some joint is rejected with {@link IllegalArgumentException}.
 *
 * <p>Conventions: φ_i is the angle of segment i's body x axis (head → tail) from the world x
 * axis, counter-clockwise seen from above (+z); the D/V bend is θ_k = φ_k − φ_{k+1}, i.e. the
 * anterior segment's rotation relative to the posterior one about +z, so a positive D/V torque
 * (+τ ẑ on S_k, −τ ẑ on S_{k+1}) increases θ_k. The worm starts straight along the world x axis,
 * head toward +x, its length centred on the origin. Skeleton points lie on the agar (z = 0); a
 * segment's centre is at its box half-height (z = r_i).
 */
public final class PlanarWorm implements WormPhysics {
    /** σ in θ_k = σ(φ_k − φ_{k+1}). */
    static final double SIGMA = 1;
    private static final double UM = 1e-6;

    private final int n;
    private final double h;
    private final double[] halfLen;
    private final double[] radius;
    private final double[] mass;
    private final double[] inertia;
    private final double[] normal;
    private final double muAx;
    private final double muLat;
    private final boolean fitted;
    private final JointTorqueModel torques;
    private final PlanarStepSolver solver;

    private double baseX;
    private double baseY;
    private double basePhi;
    private final double[] theta;
    private final double[] rate;
    private final double[] vcx;
    private final double[] vcy;
    private final double[] omega;
    private final double[] phi;
    private final double[] cx;
    private final double[] cy;
    private final double[] jx;
    private final double[] jy;
    private final double[] drive;
    private MuscleActivations lastActivations;
    private long steps;
    private long newtonIterations;
    private long unconvergedSteps;
    private boolean closed;

    /** A planar worm with the {@link PlanarOptions#DEFAULT} solver settings. */
    public PlanarWorm(WormConfig config) {
        this(config, PlanarOptions.DEFAULT);
    }

    public PlanarWorm(WormConfig config, PlanarOptions options) {
        Body body = config.body();
        n = body.segmentCount();
        h = config.numerics().stepS();
        Friction fr = config.environment().friction();
        muAx = fr.axial();
        muLat = fr.lateral();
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
            normal[i] = mass[i] * g / 4;
        }
        torques = new JointTorqueModel(config.muscles());
        PlanarJointLaw law = new PlanarJointLaw(torques);
        solver = new PlanarStepSolver(n, h, options.frictionSmoothingUmPerS() * UM,
                options.maxNewtonIterations(), law);
        theta = new double[n - 1];
        rate = new double[n - 1];
        drive = new double[n - 1];
        vcx = new double[n];
        vcy = new double[n];
        omega = new double[n];
        phi = new double[n];
        cx = new double[n];
        cy = new double[n];
        jx = new double[n - 1];
        jy = new double[n - 1];
        baseX = body.lengthUm() * UM / 2 - halfLen[0];
        baseY = 0;
        basePhi = Math.PI;
        kinematics();
    }

    @Override
    public void step(MuscleActivations activations) {
        if (closed) {
            throw new IllegalStateException("planar worm is closed");
        }
        setDrive(activations);
        int ref = n / 2;
        double rx = cx[ref];
        double ry = cy[ref];
        for (int i = 0; i < n; i++) {
            double x = cx[i] - rx;
            double y = cy[i] - ry;
            solver.setBody(i, x, y, Math.cos(phi[i]), Math.sin(phi[i]), halfLen[i], radius[i], mass[i],
                    inertia[i], normal[i], muAx, muLat);
            solver.setPreviousTwist(i, omega[i], vcx[i] + omega[i] * y, vcy[i] - omega[i] * x);
        }
        for (int k = 0; k < n - 1; k++) {
            solver.setJoint(k, jx[k] - rx, jy[k] - ry, SIGMA, theta[k], drive[k], fitted);
        }
        double x0 = cx[0] - rx;
        double y0 = cy[0] - ry;
        if (!solver.solve(omega[0], vcx[0] + omega[0] * y0, vcy[0] - omega[0] * x0, rate)) {
            throw new SimulationFailure(timeS(), "singular step system (check friction and masses)");
        }
        newtonIterations += solver.lastIterations();
        if (!solver.lastConverged()) {
            unconvergedSteps++;
        }
        for (int i = 0; i < n; i++) {
            double w = solver.twist(i, 0);
            omega[i] = w;
            vcx[i] = solver.twist(i, 1) - w * (cy[i] - ry);
            vcy[i] = solver.twist(i, 2) + w * (cx[i] - rx);
        }
        baseX += h * vcx[0];
        baseY += h * vcy[0];
        basePhi += h * omega[0];
        for (int k = 0; k < n - 1; k++) {
            rate[k] = solver.rate(k);
            theta[k] += h * rate[k];
        }
        steps++;
        validate();
        kinematics();
    }

    private void setDrive(MuscleActivations a) {
        if (a == lastActivations) {
            return;
        }
        if (a.jointCount() != n - 1) {
            throw new IllegalArgumentException("activations for " + a.jointCount() + " joints, worm has " + (n - 1));
        }
        for (int k = 0; k < n - 1; k++) {
            Torque u = torques.muscleUnit(a, k);
            if (Math.abs(u.lr()) > 1e-12) {
                throw new IllegalArgumentException("planar engine drops the L/R muscle torque and accepts only "
                        + "left/right-symmetric activations; joint " + (k + 1) + " has L/R drive " + u.lr());
            }
            drive[k] = u.dv();
        }
        lastActivations = a;
    }

    private void validate() {
        if (!Double.isFinite(baseX) || !Double.isFinite(baseY) || !Double.isFinite(basePhi)
                || !Double.isFinite(vcx[0]) || !Double.isFinite(vcy[0]) || !Double.isFinite(omega[0])) {
            throw new SimulationFailure(timeS(), "segment S1 pose or velocity is not finite");
        }
        for (int k = 0; k < n - 1; k++) {
            if (!Double.isFinite(theta[k]) || !Double.isFinite(rate[k])) {
                throw new SimulationFailure(timeS(), "joint J" + (k + 1) + " bend or rate is not finite");
            }
        }
    }

    /** Segment headings, centres and joint pivots from the reduced coordinates. */
    private void kinematics() {
        phi[0] = basePhi;
        cx[0] = baseX;
        cy[0] = baseY;
        for (int i = 0; i < n - 1; i++) {
            double ex = Math.cos(phi[i]);
            double ey = Math.sin(phi[i]);
            jx[i] = cx[i] + halfLen[i] * ex;
            jy[i] = cy[i] + halfLen[i] * ey;
            phi[i + 1] = phi[i] - SIGMA * theta[i];
            cx[i + 1] = jx[i] + halfLen[i + 1] * Math.cos(phi[i + 1]);
            cy[i + 1] = jy[i] + halfLen[i + 1] * Math.sin(phi[i + 1]);
        }
    }

    @Override
    public double timeS() {
        return steps * h;
    }

    @Override
    public BodyState snapshot() {
        double[] pts = new double[3 * (n + 1)];
        pts[0] = (cx[0] - halfLen[0] * Math.cos(phi[0])) / UM;
        pts[1] = (cy[0] - halfLen[0] * Math.sin(phi[0])) / UM;
        for (int k = 0; k < n - 1; k++) {
            pts[3 * k + 3] = jx[k] / UM;
            pts[3 * k + 4] = jy[k] / UM;
        }
        int t = n - 1;
        pts[3 * n] = (cx[t] + halfLen[t] * Math.cos(phi[t])) / UM;
        pts[3 * n + 1] = (cy[t] + halfLen[t] * Math.sin(phi[t])) / UM;
        double[] poses = new double[7 * n];
        for (int i = 0; i < n; i++) {
            poses[7 * i] = cx[i] / UM;
            poses[7 * i + 1] = cy[i] / UM;
            poses[7 * i + 2] = radius[i] / UM;
            poses[7 * i + 3] = Math.cos(phi[i] / 2);
            poses[7 * i + 6] = Math.sin(phi[i] / 2);
        }
        double[] ang = new double[2 * (n - 1)];
        double[] rt = new double[2 * (n - 1)];
        for (int k = 0; k < n - 1; k++) {
            ang[2 * k] = theta[k];
            rt[2 * k] = rate[k];
        }
        return new BodyState(timeS(), pts, poses, ang, rt);
    }

    /** Mean Newton iterations per step so far (diagnostics). */
    public double meanNewtonIterations() {
        return steps == 0 ? 0 : (double) newtonIterations / steps;
    }

    /** Mean line-search derivative evaluations per step so far (diagnostics). */
    public double meanLineSearchEvaluations() {
        return steps == 0 ? 0 : (double) solver.slopeEvaluations() / steps;
    }

    /** Steps whose Newton solve hit the iteration cap before its pattern settled (diagnostics). */
    public long unconvergedSteps() {
        return unconvergedSteps;
    }

    @Override
    public void close() {
        closed = true;
    }
}
