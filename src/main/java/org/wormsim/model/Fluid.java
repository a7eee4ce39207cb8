package org.wormsim.model;

/**
 * A Newtonian fluid the worm swims in (docs/MODEL.md §3). Its drag on the body follows
 * resistive-force theory with the coefficients of Gray &amp; Hancock (J. Exp. Biol. 32, 802, 1955)
 * for a slender body of radius a undulating with wavelength q, q taken as the body length L:
 * c_N = 4πη / (ln(2q/a) + 1/2) across the body and c_T = 2πη / (ln(2q/a) − 1/2) along it, per unit
 * length (for C. elegans, L/a ≈ 25, c_N/c_T ≈ 1.55).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param viscosityMPaS the fluid's dynamic viscosity η, mPa·s (water at 20 °C: 1)
 */
public record Fluid(double viscosityMPaS) {
    public Fluid {
        Check.range("viscosityMPaS", viscosityMPaS, 0.1, 1e7, "from a tenth of water's to a stiff gel");
    }

    /** ln(2q/a) with q = the body length and a = its largest half-width. */
    private static double logSlenderness(Body body) {
        double a = 0;
        for (int i = 0; i < body.segmentCount(); i++) {
            a = Math.max(a, body.segment(i).radiusUm());
        }
        return Math.log(2 * body.lengthUm() / a);
    }

    /** c_N, the drag per unit length across the body, N·s/m². */
    public double normalDragNsPerM2(Body body) {
        return 4 * Math.PI * viscosityMPaS * 1e-3 / (logSlenderness(body) + 0.5);
    }

    /** c_T, the drag per unit length along the body, N·s/m². */
    public double tangentialDragNsPerM2(Body body) {
        return 2 * Math.PI * viscosityMPaS * 1e-3 / (logSlenderness(body) - 0.5);
    }
}
