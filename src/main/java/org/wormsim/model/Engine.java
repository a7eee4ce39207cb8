package org.wormsim.model;

/** Which formulation of the physics runs the worm. */
public enum Engine {
    /** Full 3D rigid bodies on ode4j: boxes, 2-DOF joints, contacts with the agar plane. */
    ODE_3D,
    /** Fast planar mode: the same body in the agar plane, validated against {@link #ODE_3D}. */
    PLANAR
}
