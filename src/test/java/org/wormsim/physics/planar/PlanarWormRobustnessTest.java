package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.JointTorqueModel;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * The planar engine outside the paper's parameters: strong muscles on a soft cuticle once made the
 * bend run away (a cell "pushing" on the linear Hill line's negative branch) and made steps
 * non-convex. Both are fixed in the model and the solver (docs/PHYSICS.md, "Robustness").
 */
class PlanarWormRobustnessTest {
    private static final String UNIFORM = "cpg.weights=[1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1]";

    private static WormConfig config(String... sets) {
        return ModelConfigs.loader().load(null, List.of(sets));
    }

    /** With the old model the bend of J19 grew to 3.6e6 rad from t ≈ 6.8 s and the body flew off. */
    @Test
    void strongMusclesWithUniformWeightsCrawlWithBoundedBends() {
        MeasuredRun.Result r = MeasuredRun.run(config(UNIFORM, "muscles.fMaxNm=5e-12"),
                new MeasuredRun.Plan(30, 5, 25, 0));
        assertTrue(r.complete(), () -> r.recording().failure().getMessage());
        for (SkeletonFrame f : r.recording().frames()) {
            for (int k = 0; k < f.spine().size(); k++) {
                assertTrue(Math.hypot(f.spine().x(k), f.spine().y(k)) < 10_000, "frame " + f.index() + " left the plate");
            }
        }
        ClipFeatures c = r.features();
        for (int j = 1; j <= c.jointCount(); j++) {
            assertTrue(c.bendStats(j).meanAbs() < Math.PI / 2, "joint " + j);
        }
        assertTrue(c.meanForwardSpeedUmPerS() > 0 && c.meanForwardSpeedUmPerS() < 500, "speed " + c.meanForwardSpeedUmPerS());
    }

    /**
     * 3× F_max on a 0.3× cuticle with 0.3× damping: the least joint stiffness is −3.6·10⁻¹¹ N·m/rad,
     * so the default 2.5 ms step alone would not be convex (h|k| &gt; b); the engine sub-steps, and its
     * gait then matches a quarter step within the 2 % the step-convergence test of the paper's worm
     * allows (PlanarWormLocomotionTest).
     */
    @Test
    void theStrongestSoftestLeastDampedCornerIsConvexAndStepConverged() {
        String[] corner = {"muscles.fMaxNm=7.5e-12", "muscles.cuticleStiffnessNmPerRad=3e-12",
            "muscles.pressureNm=1.885e-13", "muscles.dampingNmsPerRad=6e-14", "environment.friction.lateral=1"};
        WormConfig coarse = config(corner);
        PlanarJointLaw law = new PlanarJointLaw(new JointTorqueModel(coarse.muscles()));
        double maxDrive = 2 * Math.cos(Math.toRadians(30));
        double kMin = 0.8 * 3e-12 - maxDrive * (7.5e-12 / (Math.PI / 10) - 0.5 * 3e-12);
        assertEquals(kMin, law.minStiffness(maxDrive), 1e-24);
        assertTrue(2.5e-3 * -kMin > 6e-14, "a single 2.5 ms step would be non-convex");
        int m = law.convexSubSteps(2.5e-3, true, 30);
        double hs = 2.5e-3 / m;
        assertTrue(m > 1 && hs * kMin + law.fittedDamping(hs, law.maxStiffness(maxDrive)) > 0, "m = " + m);

        String[] fine = java.util.Arrays.copyOf(corner, corner.length + 1);
        fine[corner.length] = "numerics.stepMs=0.625";
        ClipFeatures a = MeasuredRun.run(coarse, new MeasuredRun.Plan(20, 5, 25, 0)).features();
        ClipFeatures b = MeasuredRun.run(config(fine), new MeasuredRun.Plan(20, 5, 25, 0)).features();
        assertEquals(b.meanForwardSpeedUmPerS(), a.meanForwardSpeedUmPerS(), 0.02 * b.meanForwardSpeedUmPerS());
        assertEquals(b.amplitudePercent(), a.amplitudePercent(), 0.02 * b.amplitudePercent());
        assertEquals(b.meanAbsBendRad(10), a.meanAbsBendRad(10), 0.02 * b.meanAbsBendRad(10));
    }
}
