package org.wormsim.physics.ode;

import org.ode4j.ode.DJoint.PARAM_N;
import org.ode4j.ode.DUniversalJoint;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Muscles;
import org.wormsim.physics.JointTorqueModel;
import org.wormsim.physics.Torque;

/**
 * Applies the joint torques of docs/MODEL.md §2 implicitly, as a spring–damper joint stop solved inside
 * ODE's constraint solver (a linearised stop per step, with exponentially fitted damping). Each step,
 * per joint and per axis (D/V, L/R):
 * <ol>
 * <li>the elastic torque τ = M + S + P at the current angle θ (via {@link JointTorqueModel}) and
 * the local stiffness k = −∂τ/∂θ of that axis, floored at {@code stiffnessFloor · k_s};</li>
 * <li>a two-sided stop (LoStop = HiStop) at θ_eq = θ + τ/k, the linearised equilibrium;</li>
 * <li>StopERP = hk/(hk + b'), StopCFM = 1/(hk + b'): a spring k and damper b' integrated by
 * backward Euler in the solver. With {@code fittedDamping}, b' = hk/(e^{hk/b} − 1) (so
 * ERP = 1 − e^{−hk/b}): the step then reproduces exactly the first-order relaxation
 * θ_eq + (θ − θ_eq)e^{−hk/b} of a joint with negligible inertia under a constant load; b' → b − hk/2
 * as h → 0. Without it, b' = b (plain backward Euler, relaxation factor b/(b + hk)).</li>
 * </ol>
 * With a force–velocity law the muscle torque is first linearised in the bend rate about the joint's
 * current rate ({@link JointTorqueModel#linearised}): its drive replaces the muscle drive and its
 * damping is added to b on each axis.
 * Angles are taken from ODE's universal joint with the signs {@link #SIGN_DV} / {@link #SIGN_LR}
 * so that positive D/V torque increases θ_dv and positive θ_lr lifts the posterior segment.
 */
final class JointDrive {
    /** θ_dv = SIGN_DV · ODE angle 1 (ODE measures body 1 relative to body 2). */
    static final double SIGN_DV = -1;
    /** θ_lr = SIGN_LR · ODE angle 2. */
    static final double SIGN_LR = 1;
    /** Stops are kept inside ODE's angle range. */
    private static final double MAX_STOP = 0.9 * Math.PI;

    private final JointTorqueModel model;
    private final DUniversalJoint[] joints;
    private final double dampingInternal;
    private final boolean hill;
    private final double floorSi;
    private final boolean fitted;
    private final double springSi;
    private final double pressureSi;
    private final double epsilon;

    JointDrive(Muscles muscles, DUniversalJoint[] joints, OdeOptions options) {
        this.model = new JointTorqueModel(muscles);
        this.joints = joints;
        this.dampingInternal = OdeUnits.damping(muscles.dampingNmsPerRad());
        this.hill = muscles.forceVelocity().active();
        this.floorSi = options.stiffnessFloor() * muscles.cuticleStiffnessNmPerRad();
        this.fitted = options.fittedDamping();
        this.springSi = JointTorqueModel.SPRING_SHARE * muscles.cuticleStiffnessNmPerRad();
        this.pressureSi = muscles.pressureNm();
        this.epsilon = muscles.pressureSmoothingRad();
    }

    /**
     * Sets every joint's stops for a coming step of length h (internal units) from the activations and
     * the current angles.
     */
    void apply(MuscleActivations a, double h) {
        for (int k = 0; k < joints.length; k++) {
            DUniversalJoint j = joints[k];
            double dv = SIGN_DV * j.getAngle1();
            double lr = SIGN_LR * j.getAngle2();
            Torque tau = model.elastic(a, k, dv, lr);
            Torque u = model.muscleUnit(a, k);
            double bdv = dampingInternal;
            double blr = dampingInternal;
            if (hill) {
                JointTorqueModel.LinearisedMuscle m = model.linearised(a, k, dv, lr,
                        OdeUnits.ratePerSecond(SIGN_DV * j.getAngle1Rate()), OdeUnits.ratePerSecond(SIGN_LR * j.getAngle2Rate()));
                u = m.unit();
                double f = model.cellForce(Math.hypot(dv, lr));
                tau = new Torque(u.dv() * f, u.lr() * f).plus(model.spring(dv, lr)).plus(model.pressure(dv, lr))
                        .plus(m.cross());
                bdv += OdeUnits.damping(m.dampingDv());
                blr += OdeUnits.damping(m.dampingLr());
            }
            double mag = Math.hypot(dv, lr);
            double slope = model.cellForceSlope(mag);
            double kdv = springSi;
            double klr = springSi;
            if (mag > 0) {
                kdv -= u.dv() * slope * dv / mag;
                klr -= u.lr() * slope * lr / mag;
            }
            if (mag < epsilon) {
                kdv += pressureSi / epsilon;
                klr += pressureSi / epsilon;
            } else {
                double m3 = mag * mag * mag;
                kdv += pressureSi * lr * lr / m3;
                klr += pressureSi * dv * dv / m3;
            }
            setStop(j, PARAM_N.dParamLoStop1, PARAM_N.dParamHiStop1, PARAM_N.dParamStopERP1,
                    PARAM_N.dParamStopCFM1, SIGN_DV, dv, tau.dv(), kdv, bdv, h);
            setStop(j, PARAM_N.dParamLoStop2, PARAM_N.dParamHiStop2, PARAM_N.dParamStopERP2,
                    PARAM_N.dParamStopCFM2, SIGN_LR, lr, tau.lr(), klr, blr, h);
        }
    }

    /**
     * Sets every joint's stops for a coming step of length h (internal units) as the posture servo
     * ({@link org.wormsim.physics.PostureServo}) of stiffness {@code servoSi} N·m/rad: D/V toward
     * {@code dvTargetsRad}, L/R toward 0.
     */
    void servo(double[] dvTargetsRad, double servoSi, double h) {
        double k = OdeUnits.torque(servoSi);
        for (int i = 0; i < joints.length; i++) {
            DUniversalJoint j = joints[i];
            stop(j, PARAM_N.dParamLoStop1, PARAM_N.dParamHiStop1, PARAM_N.dParamStopERP1, PARAM_N.dParamStopCFM1,
                    SIGN_DV, dvTargetsRad[i], k, dampingInternal, h);
            stop(j, PARAM_N.dParamLoStop2, PARAM_N.dParamHiStop2, PARAM_N.dParamStopERP2, PARAM_N.dParamStopCFM2,
                    SIGN_LR, 0, k, dampingInternal, h);
        }
    }

    private void setStop(DUniversalJoint j, PARAM_N lo, PARAM_N hi, PARAM_N erpParam, PARAM_N cfmParam,
            double sign, double theta, double tauSi, double kSi, double damping, double h) {
        double k = OdeUnits.torque(Math.max(kSi, floorSi));
        stop(j, lo, hi, erpParam, cfmParam, sign, theta + OdeUnits.torque(tauSi) / k, k, damping, h);
    }

    /** A spring k and damper {@code damping} (internal units) toward {@code eqRad}, integrated by backward Euler in the solver. */
    private void stop(DUniversalJoint j, PARAM_N lo, PARAM_N hi, PARAM_N erpParam, PARAM_N cfmParam,
            double sign, double eqRad, double k, double damping, double h) {
        double eq = Math.max(-MAX_STOP, Math.min(MAX_STOP, eqRad));
        double hk = h * k;
        double b = fitted ? fittedDamping(hk, damping) : damping;
        j.setParam(lo, sign * eq);
        j.setParam(hi, sign * eq);
        j.setParam(erpParam, hk / (hk + b));
        j.setParam(cfmParam, 1 / (hk + b));
    }

    /** b' = hk / (e^{hk/b} − 1): backward Euler with b' decays by e^{−hk/b} per step. */
    static double fittedDamping(double hk, double b) {
        double x = hk / b;
        return x < 1e-8 ? b - hk / 2 : hk / Math.expm1(x);
    }
}
