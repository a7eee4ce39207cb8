package org.wormsim.model;

/**
 * How a muscle cell's force depends on how fast it shortens (docs/MODEL.md §2, "Force and
 * velocity"). With {@link Law#HILL}, the force of an active cell is scaled by Hill's hyperbola
 * (A. V. Hill, "The heat of shortening and the dynamic constants of muscle", Proc. R. Soc. B 126,
 * 136 (1938)),
 * <pre>
 *   g(v) = (1 − v/v_max) / (1 + v/(a·v_max))   for 0 ≤ v ≤ v_max,   0 beyond,   1 while lengthening (v &lt; 0)
 * </pre>
 * v the rate at which the cell's joint bends toward it (the joint's bend rate projected on the
 * cell's pulling direction), rad/s. {@link Law#NONE} keeps g ≡ 1, the original model.
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param law {@code NONE} or {@code HILL}
 * @param maxShorteningRadPerS v_max, the bend rate at which an active cell's force falls to zero, rad/s
 * @param curvature a, Hill's a/F₀: small a makes the cell nearly a constant-power motor between
 *     a·v_max and v_max
 */
public record ForceVelocity(Law law, double maxShorteningRadPerS, double curvature) {
    /** Whether the force depends on the shortening rate. */
    public enum Law {
        NONE, HILL
    }

    public ForceVelocity {
        Check.present("law", law);
        Check.range("maxShorteningRadPerS", maxShorteningRadPerS, 0.01, 1e4,
                "from a bend of 0.6° a second to 10^4 rad/s");
        Check.range("curvature", curvature, 1e-3, 10, "Hill's a/F0: 0.1 to 0.4 in most muscles");
    }

    /** Whether the force depends on the shortening rate at all. */
    public boolean active() {
        return law == Law.HILL;
    }
}
