package org.wormsim.model;

/**
 * The agar plane the worm lies on (docs/MODEL.md §3).
 *
 * @param gravityMPerS2 gravitational acceleration, m/s², &gt; 0
 * @param law which resistance the agar opposes to sliding
 * @param friction Coulomb coefficients (used by {@link AgarLaw#COULOMB})
 * @param film drag and adhesion of the liquid film (used by {@link AgarLaw#VISCOUS})
 */
public record Environment(double gravityMPerS2, AgarLaw law, Friction friction, Film film) {
    public Environment {
        Check.positive("gravityMPerS2", gravityMPerS2);
        Check.present("law", law);
        Check.present("friction", friction);
        Check.present("film", film);
    }

    public Environment withFriction(Friction f) {
        return new Environment(gravityMPerS2, law, f, film);
    }

    public Environment withFilm(Film d) {
        return new Environment(gravityMPerS2, law, friction, d);
    }

    public Environment withLaw(AgarLaw l) {
        return new Environment(gravityMPerS2, l, friction, film);
    }

    public Environment withGravity(double g) {
        return new Environment(g, law, friction, film);
    }
}
