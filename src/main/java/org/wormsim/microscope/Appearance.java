package org.wormsim.microscope;

/**
 * How the worm and its field look in a synthetic microscope clip, beyond the flat dark worm on
 * light agar: a lighter body core inside a dark rim (bright-field at higher magnification, where
 * the cuticle's edges are dark and the gut lighter), a light halo around the body (the refraction
 * ring of bright-field optics), and how uneven the illumination is. Greys are fractions of white;
 * the worm is {@value #WORM_GREY}, the agar about {@value #AGAR_GREY}.
 *
 * @param coreWidthFraction width of the lighter core as a fraction of the body's width at each
 *     segment, in [0, 0.9]; 0 for none. The core spans segments 2 … n−1, so the rim closes at both
 *     ends, as the darker head and tail of a real worm do
 * @param coreGrey grey of the core, in (0, 1)
 * @param haloUm width of the halo beyond the body's edge, µm ≥ 0; 0 for none
 * @param haloGrey grey of the halo, in (0, 1)
 * @param vignette relative darkening of the illumination at the image corners, in [0, 1)
 * @param tilt relative brightness change of the illumination from one side to the other, in [0, 1)
 */
public record Appearance(double coreWidthFraction, double coreGrey, double haloUm, double haloGrey, double vignette,
        double tilt) {
    /** Grey of the worm's body (and rim). */
    public static final double WORM_GREY = 0.22;
    /** Mean grey of the agar texture. */
    public static final double AGAR_GREY = 0.80;

    public Appearance {
        if (!(coreWidthFraction >= 0 && coreWidthFraction <= 0.9) || !(coreGrey > 0 && coreGrey < 1)
                || !(haloUm >= 0 && haloUm < 1000) || !(haloGrey > 0 && haloGrey < 1) || !(vignette >= 0 && vignette < 1)
                || !(tilt >= 0 && tilt < 1)) {
            throw new IllegalArgumentException("appearance out of range: core " + coreWidthFraction + " at " + coreGrey
                    + ", halo " + haloUm + " µm at " + haloGrey + ", vignette " + vignette + ", tilt " + tilt);
        }
    }

    /** The defaults of {@code wormsim render}: a uniformly dark worm, no halo, mildly uneven light. */
    public static Appearance standard() {
        return new Appearance(0, 0.75, 0, 0.92, 0.18, 0.10);
    }

    public boolean hasCore() {
        return coreWidthFraction > 0;
    }

    public boolean hasHalo() {
        return haloUm > 0;
    }
}
