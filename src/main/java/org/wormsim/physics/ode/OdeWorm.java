package org.wormsim.physics.ode;

import org.ode4j.math.DQuaternion;
import org.ode4j.math.DQuaternionC;
import org.ode4j.math.DVector3C;
import org.ode4j.ode.DBody;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.BodyState;
import org.wormsim.model.Environment;
import org.wormsim.model.LyingPose;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;
import org.wormsim.physics.PostureServo;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.physics.WormPhysics;

/**
 * The full-3D engine (docs/MODEL.md §1–3, docs/PHYSICS.md): 25 boxes joined by 24 universal joints on
 * ode4j, joint torques of {@link JointTorqueModel} applied implicitly as joint stops
 * ({@link JointDrive}), ODE's exact solver ({@code DWorld.step}) at the fixed step
 * {@code numerics.stepS()}, and the agar of the config's law:
 * <ul>
 * <li>{@link AgarLaw#VISCOUS}: {@link ViscousAgar}, unilateral support and drag as unbounded rows.
 * The contact set is solved exactly each step by an active-set iteration: the step is taken with the
 * current set; if a support row pulled (the point should lift off) or a point out of contact sank
 * into the agar, the set is corrected, the bodies are restored to the start of the step and the step
 * is taken again (at most {@value #MAX_CONTACT_ITERATIONS} times; a step that still disagrees is
 * redone as two half steps and counted in {@link #unconvergedSteps()}). This is the active-set method for the linear
 * complementarity problem of unilateral contact (e.g. Murty 1988, ch. 2), run outside ODE so that
 * ODE only ever sees unbounded rows.</li>
 * <li>{@link AgarLaw#COULOMB}: {@link AgarContacts}, ODE contact joints with the planar engine's Coulomb
 * law (friction bounds from the weight, two contacts a box), solved by ODE's pivoting LCP solver.</li>
 * </ul>
 * A step that leaves a joint open by more than {@value #SPLIT_GAP} of the shorter segment is redone
 * as two half steps (error control by step halving, recursively, at most {@value #MAX_SPLITS} times),
 * so the fixed output step holds where a part turns fast. Internal units are {@link OdeUnits}; {@link #snapshot()} is in µm, s and rad. Deterministic: the
 * same config and activations give bit-identical states. Not thread-safe; one instance per thread.
 */
public final class OdeWorm implements WormPhysics {
    /** Solves of one step before its contact set is accepted as it is. */
    static final int MAX_CONTACT_ITERATIONS = 8;
    /** A step that opens a joint wider than this fraction of the shorter segment is halved. */
    static final double SPLIT_GAP = 0.01;
    /** Halvings of one step at most. */
    static final int MAX_SPLITS = 4;
    /** A support row pulling harder than this share of the lightest segment's weight releases its point. */
    private static final double RELEASE_SHARE = 1e-3;
    /** A point out of contact that sinks deeper than this (µm) is put back in contact. */
    private static final double ADMIT_DEPTH_UM = 0.01;

    private final OdeWormBody worm;
    private final AgarContacts coulomb;
    private final ViscousAgar viscous;
    private final JointDrive drive;
    private final OdeWormState state;
    private final double stepS;
    private final double hInternal;
    private final int joints;
    private final double releaseForce;
    private final double admitDepth;
    private final double[] saved;
    private final double[][] levelStart;
    /** A replay's servo ({@link #stepPosed}): stiffness, N·m/rad; bends at the step's start and end; the targets of a sub-step. */
    private final double servoK;
    private final double[] servoFrom;
    private final double[] servoTo;
    private final double[] servoNow;
    private boolean posed;
    private long steps;
    private long solves;
    private long unconverged;
    private long unconvergedSolves;
    private long splits;
    private long unsettled;

    /** The engine with the default {@link OdeOptions}. */
    public OdeWorm(WormConfig config) {
        this(config, OdeOptions.defaults());
    }

    public OdeWorm(WormConfig config, OdeOptions options) {
        this.stepS = config.numerics().stepS();
        this.hInternal = OdeUnits.time(stepS);
        this.joints = config.body().jointCount();
        Environment env = config.environment();
        this.worm = new OdeWormBody(config.body(), env.immersed() ? 0 : env.gravityMPerS2());
        AgarContacts c = null;
        ViscousAgar v = null;
        try {
            if (env.viscousDrag()) {
                v = new ViscousAgar(worm, env.axialDragNsPerM2(config.body()), env.lateralDragNsPerM2(config.body()),
                        env.film().adhesionNPerM(), env.immersed(), options.contactErp(), options.contactCfm());
            } else {
                c = new AgarContacts(worm, config.environment().friction(), env.gravityMPerS2(), options);
            }
        } finally {
            if (c == null && v == null) {
                worm.close();
            }
        }
        this.coulomb = c;
        this.viscous = v;
        this.drive = new JointDrive(config.muscles(), worm.joints, options);
        this.state = new OdeWormState(worm, options.gapFraction());
        double lightest = Double.MAX_VALUE;
        for (DBody b : worm.bodies) {
            lightest = Math.min(lightest, b.getMass().getMass());
        }
        this.releaseForce = RELEASE_SHARE * lightest * OdeUnits.accel(config.environment().gravityMPerS2());
        this.admitDepth = OdeUnits.length(ADMIT_DEPTH_UM);
        this.saved = new double[13 * worm.segmentCount()];
        this.levelStart = new double[MAX_SPLITS][13 * worm.segmentCount()];
        this.servoK = PostureServo.stiffnessNmPerRad(config.muscles(), stepS);
        this.servoFrom = new double[joints];
        this.servoTo = new double[joints];
        this.servoNow = new double[joints];
    }

    @Override
    public void step(MuscleActivations activations) {
        if (worm.isClosed()) {
            throw new IllegalStateException("OdeWorm is closed");
        }
        if (activations.jointCount() != joints) {
            throw new IllegalArgumentException("activations for " + activations.jointCount() + " joints, body has " + joints);
        }
        posed = false;
        fullStep(activations);
    }

    /**
     * One step with the muscles relaxed and every D/V bend driven by the {@link PostureServo} along the
     * straight line from its value now to {@code bendsRad} at the step's end (L/R bends toward 0).
     */
    @Override
    public void stepPosed(double[] bendsRad) {
        if (worm.isClosed()) {
            throw new IllegalStateException("OdeWorm is closed");
        }
        if (bendsRad.length != joints) {
            throw new IllegalArgumentException("bends for " + bendsRad.length + " joints, body has " + joints);
        }
        for (int k = 0; k < joints; k++) {
            servoFrom[k] = JointDrive.SIGN_DV * worm.joints[k].getAngle1();
        }
        System.arraycopy(bendsRad, 0, servoTo, 0, joints);
        posed = true;
        fullStep(MuscleActivations.relaxed(joints));
    }

    /**
     * Lays the body at rest in {@code pose}, every box on the agar (centre at z = r_i) turned about the
     * vertical to its segment's direction; the joints, set up straight, then read the pose's bends.
     */
    @Override
    public void place(LyingPose pose) {
        double[] phi = pose.segmentDirectionsRad();
        if (steps > 0 || phi.length != worm.segmentCount()) {
            throw new IllegalArgumentException("a pose of " + joints + " bends is placed before the first step");
        }
        double x = OdeUnits.length(pose.headXUm());
        double y = OdeUnits.length(pose.headYUm());
        for (int i = 0; i < phi.length; i++) {
            double l = worm.halfLength[i];
            DBody b = worm.bodies[i];
            b.setPosition(x + l * Math.cos(phi[i]), y + l * Math.sin(phi[i]), worm.radius[i]);
            b.setQuaternion(new DQuaternion(Math.cos(phi[i] / 2), 0, 0, Math.sin(phi[i] / 2)));
            b.setLinearVel(0, 0, 0);
            b.setAngularVel(0, 0, 0);
            x += 2 * l * Math.cos(phi[i]);
            y += 2 * l * Math.sin(phi[i]);
        }
    }

    private void fullStep(MuscleActivations activations) {
        long before = unconvergedSolves;
        advance(activations, hInternal, 0, 0);
        if (unconvergedSolves > before) {
            unconverged++;
        }
        steps++;
        state.validate(timeS());
    }

    /**
     * Takes a step of length h; if it leaves a joint open by more than {@value #SPLIT_GAP} of the
     * shorter segment (a part turning fast, e.g. a lifted tail without drag, outruns the linearised
     * joint rows), the step is taken again as two halves, down to 1/2^{@value #MAX_SPLITS} of the step.
     */
    private void advance(MuscleActivations activations, double h, int level, double at) {
        if (level < MAX_SPLITS) {
            save(levelStart[level]);
        }
        boolean settled = takeStep(activations, h, (at + h) / hInternal);
        if (level < MAX_SPLITS && (!settled || state.gapFractionNow() > SPLIT_GAP)) {
            restore(levelStart[level]);
            if (settled) {
                splits++;
            } else {
                unconvergedSolves++;
            }
            advance(activations, h / 2, level + 1, at);
            advance(activations, h / 2, level + 1, at + h / 2);
        } else if (!settled) {
            unsettled++;
        }
    }

    /**
     * One step of length h ending at fraction {@code end} of the whole step; false if the viscous
     * law's contact set did not settle.
     */
    private boolean takeStep(MuscleActivations activations, double h, double end) {
        if (posed) {
            for (int k = 0; k < joints; k++) {
                servoNow[k] = servoFrom[k] + end * (servoTo[k] - servoFrom[k]);
            }
            drive.servo(servoNow, servoK, h);
        } else {
            drive.apply(activations, h);
        }
        if (viscous != null) {
            return stepViscous(h);
        }
        coulomb.build(h);
        try {
            solve(h);
        } finally {
            coulomb.clear();
        }
        return true;
    }

    private boolean stepViscous(double h) {
        viscous.startStep(admitDepth, h);
        viscous.recordHeights();
        save(saved);
        for (int it = 1;; it++) {
            viscous.build();
            solve(h);
            boolean released = viscous.release(releaseForce);
            boolean admitted = viscous.admit(admitDepth);
            if (!released && !admitted) {
                return true;
            }
            if (it == MAX_CONTACT_ITERATIONS) {
                return false;
            }
            restore(saved);
        }
    }

    private void solve(double h) {
        try {
            worm.world.step(h);
            solves++;
        } catch (RuntimeException e) {
            throw new SimulationFailure(timeS(), "ODE solver failed: " + e);
        }
    }

    private void save(double[] saved) {
        for (int i = 0; i < worm.segmentCount(); i++) {
            DBody b = worm.bodies[i];
            int o = 13 * i;
            put(saved, o, b.getPosition());
            DQuaternionC q = b.getQuaternion();
            saved[o + 3] = q.get0();
            saved[o + 4] = q.get1();
            saved[o + 5] = q.get2();
            saved[o + 6] = q.get3();
            put(saved, o + 7, b.getLinearVel());
            put(saved, o + 10, b.getAngularVel());
        }
    }

    private void restore(double[] saved) {
        for (int i = 0; i < worm.segmentCount(); i++) {
            DBody b = worm.bodies[i];
            int o = 13 * i;
            b.setPosition(saved[o], saved[o + 1], saved[o + 2]);
            b.setQuaternion(new DQuaternion(saved[o + 3], saved[o + 4], saved[o + 5], saved[o + 6]));
            b.setLinearVel(saved[o + 7], saved[o + 8], saved[o + 9]);
            b.setAngularVel(saved[o + 10], saved[o + 11], saved[o + 12]);
        }
    }

    private static void put(double[] a, int o, DVector3C v) {
        a[o] = v.get0();
        a[o + 1] = v.get1();
        a[o + 2] = v.get2();
    }

    @Override
    public double timeS() {
        return steps * stepS;
    }

    @Override
    public BodyState snapshot() {
        return state.snapshot(timeS());
    }

    /**
     * Steps whose contact set was still changing after {@value #MAX_CONTACT_ITERATIONS} solves and
     * that were therefore redone as two half steps.
     */
    @Override
    public long unconvergedSteps() {
        return unconverged;
    }

    /**
     * Steps at the smallest split whose contact set still had not settled and that were kept with
     * the set of their last solve (diagnostics).
     */
    long unsettledSteps() {
        return unsettled;
    }

    /** Step halvings for an open joint so far (see {@link #advance}). */
    long splits() {
        return splits;
    }

    /** ODE solves so far (more than the steps when contact sets were corrected or steps halved). */
    long solves() {
        return solves;
    }

    /** Constraint rows of the agar in the last solve (for measurements). */
    int lastAgarRows() {
        return viscous != null ? viscous.rows() : 3 * coulomb.count();
    }

    /** Support points in contact now (viscous law; for measurements and tests). */
    public int contactPoints() {
        return viscous != null ? viscous.contacts() : coulomb.count();
    }

    /** Largest joint gap so far as a fraction of the shorter adjacent segment (for measurements). */
    double worstGapFraction() {
        return state.worstGapFraction();
    }

    /** The world's bodies, for tests in this package that disturb the state. */
    DBody body(int segment) {
        return worm.bodies[segment];
    }

    @Override
    public void close() {
        if (!worm.isClosed()) {
            if (coulomb != null) {
                coulomb.close();
            }
            if (viscous != null) {
                viscous.close();
            }
            worm.close();
        }
    }
}
