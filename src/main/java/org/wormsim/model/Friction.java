package org.wormsim.model;

/**
 * Anisotropic Coulomb friction between a segment and the agar (docs/MODEL.md §3): the friction force
 * bound along each direction is μ times the normal force.
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param axial μ_ax along the segment axis
 * @param lateral μ_lat across the segment
 */
public record Friction(double axial, double lateral) {
    public Friction {
        Check.range("axial", axial, 0, 100, "a Coulomb coefficient; 0 is frictionless");
        Check.range("lateral", lateral, 0, 100, "a Coulomb coefficient; 0 is frictionless");
    }
}
