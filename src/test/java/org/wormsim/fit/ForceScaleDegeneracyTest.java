package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.sim.MeasuredRun;

/**
 * Why the fit cannot tell muscle strength from friction (docs/FIT.md, "What a fit can determine"):
 * the worm's motion is overdamped, so multiplying every force and torque — muscle, cuticle,
 * pressure, damping and the agar's resistance (both friction coefficients of the Coulomb law, both
 * drag coefficients of the viscous film) — by the same factor leaves the gait as it is.
 * Only their ratios are determined by a gait; the step-convergence tolerance of the planar engine
 * (2 %, PlanarWormLocomotionTest) bounds the difference.
 */
class ForceScaleDegeneracyTest {
    @Test
    void doublingEveryForceAndFrictionLeavesTheGaitUnchanged() {
        var defaults = ModelConfigs.defaults();
        var m = defaults.muscles();
        var f = defaults.environment().friction();
        var film = defaults.environment().film();
        var doubled = ModelConfigs.loader().load(null, List.of(
                "muscles.fMaxNm=" + 2 * m.fMaxNm(), "muscles.cuticleStiffnessNmPerRad=" + 2 * m.cuticleStiffnessNmPerRad(),
                "muscles.pressureNm=" + 2 * m.pressureNm(), "muscles.dampingNmsPerRad=" + 2 * m.dampingNmsPerRad(),
                "environment.friction.lateral=" + 2 * f.lateral(), "environment.friction.axial=" + 2 * f.axial(),
                "environment.film.lateralDragNsPerM2=" + 2 * film.lateralDragNsPerM2(),
                "environment.film.axialDragNsPerM2=" + 2 * film.axialDragNsPerM2()));
        MeasuredRun.Plan plan = new MeasuredRun.Plan(20, 5, 25, 0);
        ClipFeatures a = MeasuredRun.run(defaults, plan).features();
        ClipFeatures b = MeasuredRun.run(doubled, plan).features();
        assertEquals(a.meanForwardSpeedUmPerS(), b.meanForwardSpeedUmPerS(), 0.02 * a.meanForwardSpeedUmPerS());
        assertEquals(a.amplitudePercent(), b.amplitudePercent(), 0.02 * a.amplitudePercent());
        for (int j = 1; j <= a.jointCount(); j++) {
            assertEquals(a.bendStats(j).sd(), b.bendStats(j).sd(), 0.02 * a.bendStats(j).sd() + 1e-3, "joint " + j);
        }
    }
}
