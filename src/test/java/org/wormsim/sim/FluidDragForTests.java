package org.wormsim.sim;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.io.ConfigLoader;
import org.wormsim.model.WormConfig;

/**
 * A Newtonian fluid of viscosity η emulated on the viscous-film law until the media option exists:
 * the film's drag coefficients set to resistive-force theory's (Gray &amp; Hancock 1955), with the
 * body length L = 1 mm as the wavelength scale and the body radius a = 40 µm,
 * c_N = 4πη / (ln(2L/a) + 1/2) across the body and c_T = 2πη / (ln(2L/a) − 1/2) along it.
 */
final class FluidDragForTests {
    private static final double LENGTH_M = 1e-3;
    private static final double RADIUS_M = 40e-6;

    private FluidDragForTests() {
    }

    /** Normal (lateral) drag per unit length and speed, N·s/m², in a fluid of {@code viscosityMPaS}. */
    static double normalNsPerM2(double viscosityMPaS) {
        return 4 * Math.PI * viscosityMPaS * 1e-3 / (Math.log(2 * LENGTH_M / RADIUS_M) + 0.5);
    }

    /** Tangential (axial) drag per unit length and speed, N·s/m². */
    static double tangentialNsPerM2(double viscosityMPaS) {
        return 2 * Math.PI * viscosityMPaS * 1e-3 / (Math.log(2 * LENGTH_M / RADIUS_M) - 0.5);
    }

    /** The default model with {@code sets} applied, in a fluid of {@code viscosityMPaS}. */
    static WormConfig inFluid(double viscosityMPaS, String... sets) {
        List<String> all = new ArrayList<>(List.of(sets));
        all.add("environment.film.lateralDragNsPerM2=" + normalNsPerM2(viscosityMPaS));
        all.add("environment.film.axialDragNsPerM2=" + tangentialNsPerM2(viscosityMPaS));
        return ConfigLoader.model().load(null, all);
    }
}
