package org.wormsim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Medium;
import org.wormsim.model.WormConfig;

/** The gait-adaptation experiment's variants put each run where its label says, whatever the base's medium. */
class GaitAdaptationVariantsTest {
    @Test
    void agarRowsAreOnAgarAndFluidRowsInTheirFluidEvenFromASwimmingBase() {
        WormConfig water = ModelConfigs.loader().load(null, List.of("environment.medium=FLUID"));
        List<Variant> v = new GaitAdaptation().variants(water);
        assertEquals(2 * (GaitAdaptation.VISCOSITIES_MPAS.length + GaitAdaptation.FILM_SCALES.length), v.size());
        for (Variant x : v) {
            boolean agar = x.label().contains("agar");
            assertEquals(agar ? Medium.AGAR : Medium.FLUID, x.config().environment().medium(), x.label());
            if (!agar) {
                assertEquals(x.settings().get("viscosity_mpa_s"), x.config().environment().fluid().viscosityMPaS(), 0,
                        x.label());
            }
        }
    }

    @Test
    void onCoulombFrictionTheAgarRowIsOneUnstretchedRunNotPlacedOnTheViscosityAxis() {
        WormConfig paper = ModelConfigs.loader().load("paper", null, List.of());
        GaitAdaptation e = new GaitAdaptation();
        List<Variant> agar = e.variants(paper).stream().filter(x -> x.label().contains("agar")).toList();
        assertEquals(2, agar.size(), "one agar row per controller");
        var base = new org.wormsim.sim.MeasuredRun.Plan(13, 3, 25, 0);
        for (Variant x : agar) {
            assertEquals(true, Double.isNaN(x.settings().get("equivalent_viscosity_mpa_s")), x.label());
            assertEquals(base, e.plan(x, base), x.label());
        }
    }
}
