package org.wormsim.model;

/** What the worm moves in (docs/MODEL.md §3). */
public enum Medium {
    /** Lying on the agar plane under gravity, resisted by the agar's law ({@link Environment#law()}). */
    AGAR,
    /**
     * Immersed in a Newtonian fluid of viscosity {@link Environment#fluid()}, in a layer thin enough
     * to keep it in the focal plane: resistive-force drag on every segment, no contact with the
     * plate, no gravity.
     */
    FLUID
}
