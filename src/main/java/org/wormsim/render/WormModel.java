package org.wormsim.render;

import com.jme3.material.Material;
import com.jme3.math.Quaternion;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.shape.Box;
import com.jme3.scene.shape.Cylinder;
import org.wormsim.microscope.Appearance;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * One worm of a {@link WormScene}: one box per segment (length l_i, cross-section 2r_i, as in the
 * model); in the microscope style also a vertical disc at each joint filling the wedge the two
 * boxes leave on the outside of a bend, and, as the {@link Appearance} asks, a lighter flat core on
 * top of the inner segments and a light flat halo under the body. {@link #mirror} moves every part
 * to a {@link BodyState}'s pose; the worms of a scene share their materials.
 */
final class WormModel {
    /** Height of the halo above the agar, µm: below the body, above the plate. */
    private static final float HALO_LIFT = 0.3f;

    /**
     * The materials the worms of a scene share.
     *
     * @param body the body (and rim)
     * @param head the head segment (the body's in the microscope style)
     * @param core the lighter core
     * @param halo the light halo
     */
    record Materials(Material body, Material head, Material core, Material halo) {
        Materials {
            if (body == null || head == null || core == null || halo == null) {
                throw new IllegalArgumentException("need all four materials");
            }
        }
    }

    private final Node node;
    private final Geometry[] segments;
    /** Microscope style only: a vertical disc at each joint filling the wedge between two boxes. */
    private final Geometry[] joints;
    /** Microscope style with a body core: a lighter flat box (and disc) on top of each inner segment (joint). */
    private final Geometry[] cores;
    private final Geometry[] coreJoints;
    /** Microscope style with a halo: a light flat box (and disc) under each segment (joint), wider than the body. */
    private final Geometry[] halos;
    private final Geometry[] haloJoints;
    private final float coreLift;

    /**
     * @param name the node's name; its parts are named after it unless it is "worm" (the first worm)
     * @param micro microscope style (joint discs, core and halo); else the viewer's plain boxes
     */
    WormModel(String name, Body body, boolean micro, Appearance look, Materials m) {
        node = new Node(name);
        String p = name.equals("worm") ? "" : name + ".";
        segments = new Geometry[body.segmentCount()];
        for (int i = 0; i < segments.length; i++) {
            float hl = (float) body.segment(i).lengthUm() / 2f;
            float r = (float) body.segment(i).radiusUm();
            Geometry g = new Geometry(p + "S" + (i + 1), new Box(hl, r, r));
            g.setMaterial(i == 0 ? m.head() : m.body());
            segments[i] = g;
            node.attachChild(g);
        }
        joints = new Geometry[micro ? body.jointCount() : 0];
        for (int k = 0; k < joints.length; k++) {
            float r = (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm());
            Geometry g = new Geometry(p + "J" + (k + 1), new Cylinder(2, 24, r, 2 * r, true));
            g.setMaterial(m.body());
            joints[k] = g;
            node.attachChild(g);
        }
        int n = body.segmentCount();
        float maxR = 0;
        for (int i = 0; i < n; i++) {
            maxR = Math.max(maxR, (float) body.segment(i).radiusUm());
        }
        coreLift = 2 * maxR + 1;
        cores = new Geometry[micro && look.hasCore() ? n : 0];
        coreJoints = new Geometry[cores.length > 0 ? body.jointCount() : 0];
        float f = (float) look.coreWidthFraction();
        for (int i = 1; i < cores.length - 1; i++) {
            float r = f * (float) body.segment(i).radiusUm();
            cores[i] = flat(p + "C" + (i + 1), (float) body.segment(i).lengthUm() / 2f, r, m.core());
        }
        for (int k = 1; k < coreJoints.length - 1; k++) {
            float r = f * (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm());
            coreJoints[k] = disc(p + "CJ" + (k + 1), r, m.core());
        }
        halos = new Geometry[micro && look.hasHalo() ? n : 0];
        haloJoints = new Geometry[halos.length > 0 ? body.jointCount() : 0];
        float h = (float) look.haloUm();
        for (int i = 0; i < halos.length; i++) {
            halos[i] = flat(p + "H" + (i + 1), (float) body.segment(i).lengthUm() / 2f + h,
                    (float) body.segment(i).radiusUm() + h, m.halo());
        }
        for (int k = 0; k < haloJoints.length; k++) {
            float r = (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm()) + h;
            haloJoints[k] = disc(p + "HJ" + (k + 1), r, m.halo());
        }
        for (Geometry[] gs : new Geometry[][] {cores, coreJoints, halos, haloJoints}) {
            for (Geometry g : gs) {
                if (g != null) {
                    node.attachChild(g);
                }
            }
        }
    }

    Node node() {
        return node;
    }

    /** Moves every part to its pose in {@code s}. */
    void mirror(BodyState s) {
        if (s.segmentCount() != segments.length) {
            throw new IllegalArgumentException("state has " + s.segmentCount() + " segments, scene " + segments.length);
        }
        for (int i = 0; i < segments.length; i++) {
            segments[i].setLocalTranslation((float) s.pose(i, 0), (float) s.pose(i, 1), (float) s.pose(i, 2));
            segments[i].setLocalRotation(new Quaternion((float) s.pose(i, 4), (float) s.pose(i, 5),
                    (float) s.pose(i, 6), (float) s.pose(i, 3)));
        }
        for (int k = 0; k < joints.length; k++) {
            float r = ((Cylinder) joints[k].getMesh()).getRadius();
            joints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), r);
        }
        placeFlat(cores, s, coreLift);
        placeFlat(halos, s, HALO_LIFT);
        for (int k = 0; k < coreJoints.length; k++) {
            if (coreJoints[k] != null) {
                coreJoints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), coreLift);
            }
        }
        for (int k = 0; k < haloJoints.length; k++) {
            haloJoints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), HALO_LIFT);
        }
    }

    /** Lays flat boxes over (or under) their segments: the segment's position and heading, at height {@code z}. */
    private static void placeFlat(Geometry[] flat, BodyState s, float z) {
        for (int i = 0; i < flat.length; i++) {
            if (flat[i] != null) {
                flat[i].setLocalTranslation((float) s.pose(i, 0), (float) s.pose(i, 1), z);
                flat[i].setLocalRotation(new Quaternion((float) s.pose(i, 4), (float) s.pose(i, 5),
                        (float) s.pose(i, 6), (float) s.pose(i, 3)));
            }
        }
    }

    private static Geometry flat(String name, float halfLength, float halfWidth, Material m) {
        Geometry g = new Geometry(name, new Box(halfLength, halfWidth, 0.1f));
        g.setMaterial(m);
        return g;
    }

    /** A flat disc (a short vertical cylinder: jME's cylinder axis is z). */
    private static Geometry disc(String name, float r, Material m) {
        Geometry g = new Geometry(name, new Cylinder(2, 24, r, 0.2f, true));
        g.setMaterial(m);
        return g;
    }
}
