package org.wormsim.model;

/**
 * The liquid film between the worm and the agar, as the viscous law models it (docs/MODEL.md §3).
 * Drag: a piece of body of length dl sliding at velocity v feels −c_ax v_ax dl along its axis and
 * −c_lat v_lat dl across it (resistive-force theory), whatever its load. Adhesion: the film's
 * meniscus holds the body on the agar with up to {@code adhesionNPerM}·dl; a part of the body lifts
 * off only when pulled up harder than that (and than its weight).
 *
 * @param axialDragNsPerM2 c_ax, N·s/m² (force per metre of body per m/s), &gt; 0
 * @param lateralDragNsPerM2 c_lat, N·s/m², &gt; 0
 * @param adhesionNPerM capillary holding force per metre of body in contact, N/m, ≥ 0 (0: the
 *     body rests on the agar by its weight alone)
 */
public record Film(double axialDragNsPerM2, double lateralDragNsPerM2, double adhesionNPerM) {
    public Film {
        Check.positive("axialDragNsPerM2", axialDragNsPerM2);
        Check.positive("lateralDragNsPerM2", lateralDragNsPerM2);
        Check.nonNegative("adhesionNPerM", adhesionNPerM);
    }

    /** c_lat / c_ax. */
    public double anisotropy() {
        return lateralDragNsPerM2 / axialDragNsPerM2;
    }

    public Film withAdhesion(double nPerM) {
        return new Film(axialDragNsPerM2, lateralDragNsPerM2, nPerM);
    }
}
