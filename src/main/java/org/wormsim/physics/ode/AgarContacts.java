package org.wormsim.physics.ode;

import org.ode4j.math.DMatrix3C;
import org.ode4j.math.DVector3C;
import org.ode4j.ode.DBody;
import org.ode4j.ode.DContact;
import org.ode4j.ode.DJointGroup;
import org.ode4j.ode.DWorld;
import org.ode4j.ode.OdeConstants;
import org.ode4j.ode.OdeHelper;
import org.wormsim.model.Friction;

/**
 * The agar of the Coulomb law (docs/MODEL.md §3; docs/PHYSICS.md §4.2): contacts between the
 * segment boxes and the plane z = 0 with anisotropic Coulomb friction, {@code dContactMu2 |
 * dContactFDir1}, fdir1 = the segment axis projected on the plane. Contacts are rebuilt before
 * every step in a fixed order (deterministic) and emptied after it.
 * <p>
 * The planar engine's law, in ODE's rows: the four bottom corners (±l/2, ±r, −r) of a box, each
 * loaded with N = m g/4, share their velocities in pairs (the two at one end the lateral velocity
 * v_lat + ω·l/2, the two on one side the axial velocity v_ax − ω·r), so the law is exactly that of
 * two contacts on one diagonal of the bottom face (alternating from box to box, as the viscous
 * law's support) with the pairs' bounds: 2μ_ax N along the axis and 2μ_lat N across it, constant
 * ({@code mu} without {@code dContactApprox1}: a force bound, not a coefficient of the solved
 * normal force). Bounds taken from the weight, as on the planar engine, rather than from the
 * normal forces the step solves for: the roll moment of the lateral friction shifts normal force
 * between a box's corners by an amount the contact compliance sets, and friction bounded by those
 * shares made the gait depend on that compliance (measured in docs/VALIDATION.md §6); half the
 * contacts and constant bounds also halve the pivoting solver's cost. The normal rows stay
 * one-sided; a corner within the margin below carries its full friction bound, one lifted beyond
 * it has no contact and no friction.
 * <p>
 * A corner below {@code MARGIN · r} becomes a contact: penetrating (z &lt; 0) with depth −z,
 * corrected by the contact ERP; above the plane (z &gt; 0) as a <em>speculative</em> contact, depth
 * 0 and {@code dContactMotionN} = −z/h, i.e. the solver lets the point approach by at most its gap
 * this step and no further. (ODE clamps a negative depth to 0, which would hold a point that is
 * slightly above the plane where it is: every small drift upward would then be kept, a ratchet
 * that would float the body.)
 */
final class AgarContacts implements AutoCloseable {
    /** A support point becomes a contact when it is below MARGIN · r_i (above the plane: speculative). */
    static final double MARGIN = 1.0;
    private static final int MODE = OdeConstants.dContactMu2 | OdeConstants.dContactFDir1
            | OdeConstants.dContactSoftERP | OdeConstants.dContactSoftCFM;

    private final DWorld world;
    private final OdeWormBody worm;
    /** Friction bounds of each box's contacts, internal force units: 2μ_ax·m_i g/4 and 2μ_lat·m_i g/4. */
    private final double[] axialBound;
    private final double[] lateralBound;
    private final double erp;
    private final double cfm;
    private final DJointGroup group = OdeHelper.createJointGroup();
    private int count;

    AgarContacts(OdeWormBody worm, Friction friction, double gravityMPerS2, OdeOptions options) {
        this.world = worm.world;
        this.worm = worm;
        int n = worm.segmentCount();
        axialBound = new double[n];
        lateralBound = new double[n];
        double g = OdeUnits.accel(gravityMPerS2);
        for (int i = 0; i < n; i++) {
            double perCorner = worm.bodies[i].getMass().getMass() * g / 4;
            axialBound[i] = 2 * friction.axial() * perCorner;
            lateralBound[i] = 2 * friction.lateral() * perCorner;
        }
        this.erp = options.contactErp();
        this.cfm = options.contactCfm();
    }

    /** Creates the contact joints of a coming step of length h (internal units); returns how many. */
    int build(double h) {
        count = 0;
        for (int i = 0; i < worm.segmentCount(); i++) {
            DBody b = worm.bodies[i];
            DMatrix3C r = b.getRotation();
            double fx = r.get(0, 0);
            double fy = r.get(1, 0);
            double fn = Math.hypot(fx, fy);
            if (fn < 1e-9) {
                fx = 1;
                fy = 0;
                fn = 1;
            }
            fx /= fn;
            fy /= fn;
            int side = i % 2 == 0 ? 1 : -1;
            corner(i, b, r, 1, side, fx, fy, h);
            corner(i, b, r, -1, -side, fx, fy, h);
        }
        return count;
    }

    /** A contact at the bottom corner (sx·l/2, sy·r, −r) if it is within the margin of the plane. */
    private void corner(int i, DBody b, DMatrix3C r, int sx, int sy, double fx, double fy, double h) {
        DVector3C c = b.getPosition();
        double bx = sx * worm.halfLength[i];
        double by = sy * worm.radius[i];
        double bz = -worm.radius[i];
        double x = c.get0() + r.get(0, 0) * bx + r.get(0, 1) * by + r.get(0, 2) * bz;
        double y = c.get1() + r.get(1, 0) * bx + r.get(1, 1) * by + r.get(1, 2) * bz;
        double z = c.get2() + r.get(2, 0) * bx + r.get(2, 1) * by + r.get(2, 2) * bz;
        if (z < MARGIN * worm.radius[i]) {
            add(i, b, x, y, z, Math.max(0, -z), Math.max(0, z), fx, fy, h);
        }
    }

    private void add(int i, DBody b, double x, double y, double z, double depth, double gap, double fx, double fy,
            double h) {
        DContact ct = new DContact();
        ct.surface.mode = MODE;
        if (gap > 0) {
            ct.surface.mode |= OdeConstants.dContactMotionN;
            ct.surface.motionN = -gap / h;
        }
        ct.surface.mu = axialBound[i];
        ct.surface.mu2 = lateralBound[i];
        ct.surface.soft_erp = erp;
        ct.surface.soft_cfm = cfm;
        ct.geom.pos.set(x, y, z);
        ct.geom.normal.set(0, 0, 1);
        ct.geom.depth = depth;
        ct.fdir1.set(fx, fy, 0);
        OdeHelper.createContactJoint(world, group, ct).attach(b, null);
        count++;
    }

    /** Removes this step's contacts. */
    void clear() {
        group.empty();
    }

    int count() {
        return count;
    }

    @Override
    public void close() {
        group.destroy();
    }
}
