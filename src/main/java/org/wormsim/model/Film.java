package org.wormsim.model;

/**
 * The liquid film between the worm and the agar, as the viscous law models it (docs/MODEL.md §3).
 * Drag: a piece of body of length dl sliding at velocity v feels −c_ax v_ax dl along its axis and
 * −c_lat v_lat dl across it (resistive-force theory), whatever its load. Adhesion: the film's
 * meniscus holds the body on the agar with up to {@code adhesionNPerM}·dl; a part of the body lifts
 * off only when pulled up harder than that (and than its weight).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param axialDragNsPerM2 c_ax, N·s/m² (force per metre of body per m/s)
 * @param lateralDragNsPerM2 c_lat, N·s/m²
 * @param adhesionNPerM capillary holding force per metre of body in contact, N/m (0: the
 *     body rests on the agar by its weight alone)
 */
public record Film(double axialDragNsPerM2, double lateralDragNsPerM2, double adhesionNPerM) {
    /** The largest drag either coefficient may take (a gel), N·s/m². */
    public static final double MAX_DRAG_NS_PER_M2 = 1e3;

    public Film {
        Check.range("axialDragNsPerM2", axialDragNsPerM2, 1e-5, MAX_DRAG_NS_PER_M2, "from 1/2000 of a wet agar film's 0.022 N·s/m² to a gel");
        Check.range("lateralDragNsPerM2", lateralDragNsPerM2, 1e-5, MAX_DRAG_NS_PER_M2, "from 1/20000 of a wet agar film's 0.22 N·s/m² to a gel");
        Check.range("adhesionNPerM", adhesionNPerM, 0, 10, "at most 70 times two water menisci's 0.144 N/m");
    }

    /** c_lat / c_ax. */
    public double anisotropy() {
        return lateralDragNsPerM2 / axialDragNsPerM2;
    }

    public Film withAdhesion(double nPerM) {
        return new Film(axialDragNsPerM2, lateralDragNsPerM2, nPerM);
    }
}
