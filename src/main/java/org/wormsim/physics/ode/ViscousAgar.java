package org.wormsim.physics.ode;

import org.ode4j.math.DMatrix3C;
import org.ode4j.math.DVector3;
import org.ode4j.math.DVector3C;
import org.ode4j.ode.DBody;
import org.ode4j.ode.DDoubleBallJoint;
import org.ode4j.ode.DJoint.DJointFeedback;
import org.ode4j.ode.DJoint.PARAM_N;
import org.ode4j.ode.OdeHelper;

/**
 * The agar of the viscous law (docs/MODEL.md §3, docs/PHYSICS.md §4.1) as constraint rows of ode4j's
 * public joints, every one of them unbounded, so that ODE's exact solver factorises each step once
 * and never pivots.
 * <p>
 * A <em>row</em> here is a {@link DDoubleBallJoint} between a point P of a segment and a world
 * anchor A on the line through P in a chosen direction e (A = P − D·e, re-placed before every step):
 * its single row acts on the velocity of P along e. With CFM = 1/c and no error reduction it is a
 * damper of coefficient c, solved implicitly (the force is −c·(e·v_P) at the end of the step); with
 * CFM ≈ 0 and error reduction it holds P on the plane z = 0 (docs/PHYSICS.md §4.1 on why this, not a
 * contact joint, whose normal row is bounded).
 * <ul>
 * <li><b>Support.</b> Two bottom corners of each box (one diagonal, alternating from segment to
 * segment, so the chain's support is as wide as the body), each a vertical row when it is in
 * contact. Contact is unilateral: a point is in contact while the row pushes; {@link OdeWorm}
 * releases a point whose row would pull and re-admits one that would sink (an exact active-set
 * solution of the complementarity problem, see {@link #release} and {@link #admit}).</li>
 * <li><b>Drag.</b> Each box with at least one point in contact gets the drag of its length l along
 * the bottom centre line, integrated exactly: an axial damper at the bottom centre (c_ax·l) and two
 * lateral dampers at the Gauss points ±l/(2√3) (c_lat·l/2 each, which also gives the exact yaw drag
 * c_lat·l³ω/12). Directions: e_ax = the segment axis projected on the plane, e_lat = ẑ × e_ax.</li>
 * </ul>
 * Immersed in a fluid layer ({@link org.wormsim.model.Medium#FLUID}), the same rows model a worm
 * swimming in a layer thin enough to keep it in the focal plane: the support rows hold every point
 * at its height both ways and never release (the layer's surfaces, not the agar's weight, confine
 * it; there is no gravity), and every box gets the fluid's drag, at its centre line since the fluid
 * surrounds it.
 */
final class ViscousAgar implements AutoCloseable {
    /** Distance of the world anchors from their points (any positive value; only the direction matters). */
    private static final double ANCHOR_DISTANCE = 1;
    private static final double GAUSS = 1 / Math.sqrt(3);

    private final OdeWormBody worm;
    private final int n;
    private final double erp;
    private final double cfm;
    private final double[] cAxial;
    private final double[] cLateral;
    /** Adhesion a support point can hold (its half of the box's length), internal force units. */
    private final double[] adhesion;
    private final DDoubleBallJoint[] support;
    private final DJointFeedback[] feedback;
    private final DDoubleBallJoint[] drag;
    /** Support point j in contact for the coming step. */
    private final boolean[] contact;
    /** Body-frame (x, y) of support point j (z = −r). */
    private final double[] px;
    private final double[] py;
    private final double[] startZ;
    /** In a fluid layer: drag on every box at its centre line, support rows that never release. */
    private final boolean immersed;
    private int rows;

    /**
     * @param axialNsPerM2 drag per unit length along the body, N·s/m²
     * @param lateralNsPerM2 drag per unit length across it, N·s/m²
     * @param adhesionNPerM the film's holding force per unit length, N/m (on agar)
     * @param immersed in a fluid instead of on the agar
     */
    ViscousAgar(OdeWormBody worm, double axialNsPerM2, double lateralNsPerM2, double adhesionNPerM, boolean immersed,
            double contactErp, double contactCfm) {
        this.worm = worm;
        this.immersed = immersed;
        this.n = worm.segmentCount();
        this.erp = contactErp;
        this.cfm = contactCfm;
        cAxial = new double[n];
        cLateral = new double[n];
        adhesion = new double[n];
        support = new DDoubleBallJoint[2 * n];
        feedback = new DJointFeedback[2 * n];
        drag = new DDoubleBallJoint[3 * n];
        contact = new boolean[2 * n];
        px = new double[2 * n];
        py = new double[2 * n];
        startZ = new double[2 * n];
        for (int i = 0; i < n; i++) {
            double l = 2 * worm.halfLength[i];
            double lengthM = OdeUnits.toUm(l) * 1e-6;
            cAxial[i] = OdeUnits.linearDamping(axialNsPerM2 * lengthM);
            adhesion[i] = OdeUnits.force(adhesionNPerM * lengthM / 2);
            cLateral[i] = OdeUnits.linearDamping(lateralNsPerM2 * lengthM / 2);
            int s = i % 2 == 0 ? 1 : -1;
            for (int c = 0; c < 2; c++) {
                int j = 2 * i + c;
                int sx = c == 0 ? 1 : -1;
                px[j] = sx * worm.halfLength[i];
                py[j] = sx * s * worm.radius[i];
                support[j] = joint(i);
                feedback[j] = new DJointFeedback();
                support[j].setFeedback(feedback[j]);
                contact[j] = true;
            }
            for (int c = 0; c < 3; c++) {
                drag[3 * i + c] = joint(i);
            }
        }
    }

    private DDoubleBallJoint joint(int i) {
        DDoubleBallJoint j = OdeHelper.createDBallJoint(worm.world);
        j.attach(worm.bodies[i], null);
        j.disable();
        return j;
    }

    /**
     * Places this step's rows for the current poses and contact set: support rows of the points in
     * contact, drag rows of the boxes touching the agar. A point in contact below the plane is pushed
     * out at the contact ERP; one above it lands on the agar exactly at the end of the step (error
     * reduction 1, the velocity −z/h). If that needs a pull larger than the film's adhesion (a part
     * that would not reach the agar within the step), {@link #release} takes the point out again and
     * it moves freely. Returns the number of rows.
     */
    int build() {
        rows = 0;
        double[] w = new double[3];
        for (int i = 0; i < n; i++) {
            DBody b = worm.bodies[i];
            boolean touching = false;
            for (int c = 0; c < 2; c++) {
                int j = 2 * i + c;
                DDoubleBallJoint row = support[j];
                if (!contact[j]) {
                    row.disable();
                    continue;
                }
                touching = true;
                world(b, px[j], py[j], -worm.radius[i], w);
                row.setAnchor1(w[0], w[1], w[2]);
                row.setAnchor2(w[0], w[1], -ANCHOR_DISTANCE);
                row.setDistance(ANCHOR_DISTANCE);
                row.setParam(PARAM_N.dParamERP1, w[2] > 0 ? 1 : erp);
                row.setParam(PARAM_N.dParamCFM1, cfm);
                row.enable();
                rows++;
            }
            DMatrix3C r = b.getRotation();
            double ex = r.get(0, 0);
            double ey = r.get(1, 0);
            double norm = Math.hypot(ex, ey);
            if (!touching || norm < 1e-9) {
                for (int c = 0; c < 3; c++) {
                    drag[3 * i + c].disable();
                }
                continue;
            }
            ex /= norm;
            ey /= norm;
            double g = GAUSS * worm.halfLength[i];
            double z = immersed ? 0 : -worm.radius[i];
            damper(drag[3 * i], b, 0, z, ex, ey, cAxial[i], w);
            damper(drag[3 * i + 1], b, g, z, -ey, ex, cLateral[i], w);
            damper(drag[3 * i + 2], b, -g, z, -ey, ex, cLateral[i], w);
            rows += 3;
        }
        return rows;
    }

    /** A damper of coefficient c on the velocity along (dx, dy, 0) of the body point (x, 0, z). */
    private void damper(DDoubleBallJoint row, DBody b, double x, double z, double dx, double dy, double c, double[] w) {
        world(b, x, 0, z, w);
        row.setAnchor1(w[0], w[1], w[2]);
        row.setAnchor2(w[0] - ANCHOR_DISTANCE * dx, w[1] - ANCHOR_DISTANCE * dy, w[2]);
        row.setParam(PARAM_N.dParamERP1, 0);
        row.setParam(PARAM_N.dParamCFM1, 1 / c);
        row.enable();
    }

    private static void world(DBody b, double x, double y, double z, double[] out) {
        DVector3C c = b.getPosition();
        DMatrix3C r = b.getRotation();
        out[0] = c.get0() + r.get(0, 0) * x + r.get(0, 1) * y + r.get(0, 2) * z;
        out[1] = c.get1() + r.get(1, 0) * x + r.get(1, 1) * y + r.get(1, 2) * z;
        out[2] = c.get2() + r.get(2, 0) * x + r.get(2, 1) * y + r.get(2, 2) * z;
    }

    /**
     * After a solve: takes out of the contact set every point whose row pulled harder than the
     * film's adhesion on it plus {@code tolerance} (internal force units). Returns whether the set
     * changed.
     */
    boolean release(double tolerance) {
        if (immersed) {
            return false;
        }
        boolean changed = false;
        for (int j = 0; j < contact.length; j++) {
            if (contact[j] && feedback[j].f1.get2() < -(adhesion[j / 2] + tolerance)) {
                contact[j] = false;
                changed = true;
            }
        }
        return changed;
    }

    /**
     * Before a step: records the height of every support point, against which {@link #admit} judges
     * whether a point out of contact moved into the agar.
     */
    void recordHeights() {
        double[] w = new double[3];
        for (int j = 0; j < contact.length; j++) {
            int i = j / 2;
            world(worm.bodies[i], px[j], py[j], -worm.radius[i], w);
            startZ[j] = w[2];
        }
    }

    /**
     * After a solve: puts into the contact set every point out of it that ended the step below the
     * plane and lower than it started by more than {@code depth} (internal units): it moved into the
     * agar. (A point that is released while still slightly below the plane, from the support's
     * regularisation, rises and stays out.) Returns whether the set changed.
     */
    boolean admit(double depth) {
        if (immersed) {
            return false;
        }
        boolean changed = false;
        double[] w = new double[3];
        for (int j = 0; j < contact.length; j++) {
            if (!contact[j]) {
                int i = j / 2;
                world(worm.bodies[i], px[j], py[j], -worm.radius[i], w);
                if (w[2] < 0 && w[2] < Math.min(0, startZ[j]) - depth) {
                    contact[j] = true;
                    changed = true;
                }
            }
        }
        return changed;
    }

    /**
     * Before a step, the contact set's start: a point above the agar by more than {@code gap}
     * (internal units) on a box the film does not hold (no adhesion) is out of contact, and a point
     * out of contact that would reach the plane within the step at its current velocity is in (so a
     * falling part lands instead of sinking first); h is the step's length (internal units).
     */
    void startStep(double gap, double h) {
        if (immersed) {
            return;
        }
        double[] w = new double[3];
        DVector3 v = new DVector3();
        for (int j = 0; j < contact.length; j++) {
            int i = j / 2;
            DBody b = worm.bodies[i];
            world(b, px[j], py[j], -worm.radius[i], w);
            if (contact[j] && adhesion[i] == 0 && w[2] > gap) {
                contact[j] = false;
            }
            if (!contact[j]) {
                b.getPointVel(w[0], w[1], w[2], v);
                if (w[2] + h * Math.min(0, v.get2()) <= 0) {
                    contact[j] = true;
                }
            }
        }
    }

    /** Support points in contact now. */
    int contacts() {
        int c = 0;
        for (boolean b : contact) {
            c += b ? 1 : 0;
        }
        return c;
    }

    /** Rows placed by the last {@link #build()}. */
    int rows() {
        return rows;
    }

    /** Normal force on support point j after the last step, internal units (for measurements). */
    double normalForce(int j) {
        return contact[j] ? feedback[j].f1.get2() : 0;
    }

    @Override
    public void close() {
        for (DDoubleBallJoint j : support) {
            j.destroy();
        }
        for (DDoubleBallJoint j : drag) {
            j.destroy();
        }
    }
}
