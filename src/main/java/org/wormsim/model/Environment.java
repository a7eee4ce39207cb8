package org.wormsim.model;

/**
 * Where the worm moves (docs/MODEL.md §3): on the agar plane, resisted by the agar's law, or
 * immersed in a fluid.
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param gravityMPerS2 gravitational acceleration, m/s² (not felt in a fluid)
 * @param medium agar or fluid
 * @param law which resistance the agar opposes to sliding (on agar)
 * @param friction Coulomb coefficients (used by {@link AgarLaw#COULOMB})
 * @param film drag and adhesion of the liquid film (used by {@link AgarLaw#VISCOUS})
 * @param fluid the fluid's viscosity (used by {@link Medium#FLUID})
 */
public record Environment(double gravityMPerS2, Medium medium, AgarLaw law, Friction friction, Film film,
        Fluid fluid) {
    public Environment {
        Check.range("gravityMPerS2", gravityMPerS2, 0.01, 1000, "Earth's 9.81 m/s² within a factor of 1000");
        Check.present("medium", medium);
        Check.present("law", law);
        Check.present("friction", friction);
        Check.present("film", film);
        Check.present("fluid", fluid);
    }

    /** Whether the worm swims: drag from the fluid on every segment, no gravity, no plate. */
    public boolean immersed() {
        return medium == Medium.FLUID;
    }

    /** Whether the resistance is a drag proportional to velocity (viscous film or fluid). */
    public boolean viscousDrag() {
        return immersed() || law == AgarLaw.VISCOUS;
    }

    /** The drag along the body per unit length, N·s/m², of the film or the fluid ({@link #viscousDrag()}). */
    public double axialDragNsPerM2(Body body) {
        return immersed() ? fluid.tangentialDragNsPerM2(body) : film.axialDragNsPerM2();
    }

    /** The drag across the body per unit length, N·s/m², of the film or the fluid. */
    public double lateralDragNsPerM2(Body body) {
        return immersed() ? fluid.normalDragNsPerM2(body) : film.lateralDragNsPerM2();
    }

    public Environment withFriction(Friction f) {
        return new Environment(gravityMPerS2, medium, law, f, film, fluid);
    }

    public Environment withFilm(Film d) {
        return new Environment(gravityMPerS2, medium, law, friction, d, fluid);
    }

    public Environment withLaw(AgarLaw l) {
        return new Environment(gravityMPerS2, medium, l, friction, film, fluid);
    }

    public Environment withGravity(double g) {
        return new Environment(g, medium, law, friction, film, fluid);
    }

    /** On the agar plane, resisted by its law. */
    public Environment onAgar() {
        return new Environment(gravityMPerS2, Medium.AGAR, law, friction, film, fluid);
    }

    /** In the fluid {@code f}. */
    public Environment inFluid(Fluid f) {
        return new Environment(gravityMPerS2, Medium.FLUID, law, friction, film, f);
    }
}
