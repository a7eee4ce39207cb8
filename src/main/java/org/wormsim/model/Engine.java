package org.wormsim.model;

/** Which formulation of the physics runs the worm. */
public enum Engine {
    /** Full 3D rigid bodies on ode4j: boxes, 2-DOF joints, contacts with the agar plane. */
    ODE_3D("ode"),
    /** Fast planar mode: the same body in the agar plane, validated against {@link #ODE_3D}. */
    PLANAR("planar");

    private final String userName;

    Engine(String userName) {
        this.userName = userName;
    }

    /** The name a user gives it ({@code --engine planar|ode}), also that of its numerics' resource. */
    public String userName() {
        return userName;
    }

    /**
     * The engine a user names: {@code planar} or {@code ode} (or the constant's name, in any case).
     *
     * @throws IllegalArgumentException naming the choices
     */
    public static Engine named(String name) {
        for (Engine e : values()) {
            if (e.userName.equalsIgnoreCase(name) || e.name().equalsIgnoreCase(name)) {
                return e;
            }
        }
        throw new IllegalArgumentException("expected planar or ode, got '" + name + "'");
    }
}
