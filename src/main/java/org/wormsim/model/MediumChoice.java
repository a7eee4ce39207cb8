package org.wormsim.model;

import java.math.BigDecimal;

/**
 * The medium a user names for a run ({@code --medium}): {@code agar} (the agar plane and its law),
 * {@code water} (a fluid of 1 mPa·s) or {@code fluid:ETA} (a fluid of viscosity ETA mPa·s).
 *
 * @param medium agar or fluid
 * @param viscosityMPaS the fluid's viscosity, mPa·s &gt; 0 (NaN on agar)
 */
public record MediumChoice(Medium medium, double viscosityMPaS) {
    /** Water at 20 °C, mPa·s. */
    public static final double WATER_MPAS = 1;

    public MediumChoice {
        Check.present("medium", medium);
        if (medium == Medium.FLUID) {
            Check.positive("viscosityMPaS", viscosityMPaS);
        }
    }

    /**
     * Parses {@code agar}, {@code water} or {@code fluid:ETA}.
     *
     * @throws IllegalArgumentException saying what is expected
     */
    public static MediumChoice parse(String text) {
        if (text.equals("agar")) {
            return new MediumChoice(Medium.AGAR, Double.NaN);
        }
        if (text.equals("water")) {
            return new MediumChoice(Medium.FLUID, WATER_MPAS);
        }
        if (text.startsWith("fluid:")) {
            double v;
            try {
                v = Double.parseDouble(text.substring("fluid:".length()));
            } catch (NumberFormatException e) {
                v = Double.NaN;
            }
            if (!(v > 0) || Double.isInfinite(v)) {
                throw new IllegalArgumentException("the viscosity must be a number > 0 (mPa·s)");
            }
            return new MediumChoice(Medium.FLUID, v);
        }
        throw new IllegalArgumentException("expected agar, water or fluid:ETA (ETA in mPa·s)");
    }

    /** {@code environment} in this medium, everything else kept. */
    public Environment applyTo(Environment environment) {
        return medium == Medium.AGAR ? environment.onAgar() : environment.inFluid(new Fluid(viscosityMPaS));
    }

    /** {@code agar}, {@code water} or {@code fluid:ETA}: what {@link #parse} reads. */
    @Override
    public String toString() {
        if (medium == Medium.AGAR) {
            return "agar";
        }
        return viscosityMPaS == WATER_MPAS ? "water"
                : "fluid:" + BigDecimal.valueOf(viscosityMPaS).stripTrailingZeros().toPlainString();
    }
}
