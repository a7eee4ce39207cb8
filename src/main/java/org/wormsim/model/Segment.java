package org.wormsim.model;

/**
 * One rigid body segment: a box of length {@code lengthUm} along the body axis and a square
 * cross-section of side {@code 2 * radiusUm} (docs/MODEL.md §1, Table 1).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param lengthUm length along the body axis, µm
 * @param radiusUm half the side of the square cross-section, µm
 */
public record Segment(double lengthUm, double radiusUm) {
    public Segment {
        Check.range("lengthUm", lengthUm, 1, 1000, "a segment of a nematode, 1 µm to 1 mm");
        Check.range("radiusUm", radiusUm, 1, 500, "a nematode's half-width, 1 µm to 0.5 mm");
    }

    /** Box volume 4 r² l, µm³. */
    public double volumeUm3() {
        return 4 * radiusUm * radiusUm * lengthUm;
    }
}
