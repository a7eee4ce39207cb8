package org.wormsim.model;

/** How the agar resists a segment sliding over it (docs/MODEL.md §3). */
public enum AgarLaw {
    /**
     * Anisotropic Coulomb friction proportional to the segment's normal load, coefficients
     * {@link Environment#friction()} (the original paper's model).
     */
    COULOMB,
    /**
     * Resistive-force drag of the lubricating film, proportional to the sliding velocity and to the
     * length in contact and independent of the load, with the film's capillary adhesion, coefficients {@link Environment#film()}.
     */
    VISCOUS
}
