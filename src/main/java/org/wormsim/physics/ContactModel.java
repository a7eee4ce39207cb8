package org.wormsim.physics;

/**
 * How each segment's box touches the agar plane z = 0 (docs/PHYSICS.md, "Contacts"). Every
 * contact carries one normal row and two friction rows, and the exact solver's cost grows with the
 * cube of the row count, so the support is both an accuracy and a speed choice.
 */
public enum ContactModel {
    /** ODE's own box–plane collider ({@code OdeHelper.collide}), up to 4 contacts per box. */
    COLLIDER,
    /** The bottom-face corners computed directly (those within a small margin of the plane): 4 when flat. */
    CORNERS4,
    /**
     * Two diagonally opposite bottom corners per box, the diagonal alternating from segment to
     * segment, so the chain's support polygon keeps its width (a line support would let the
     * straight worm roll over).
     */
    DIAGONAL2,
    /**
     * One contact per box, at the middle of one bottom long edge, the side alternating from segment
     * to segment: the cheapest support that keeps the chain from rolling over (a lone box would
     * tip, but its neighbours are twist-locked to it).
     */
    ZIGZAG1
}
