package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.wormsim.base.ConfigLoader;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.Engine;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * The simulator never returns garbage anywhere a fit may look (docs/FIT.md, "The default box"):
 * every run either completes with physically bounded output or stops with a failure that names
 * the time and the part; no run completes with a diverged state.
 */
class DefaultBoxRobustnessTest {
    private static final WormConfig DEFAULTS = ModelConfigs.defaults();
    /** A skeleton point may not be farther from the start than the body plus 2 mm/s of travel (10× a fast worm). */
    private static final double MAX_SPEED_UM_PER_S = 2000;

    /** The default free set of the agar law {@code law} plus muscle strength 0.5–3×: everywhere a fit may look, and stronger. */
    private static ParameterSpace space(AgarLaw law) {
        List<FreeParameter> p = new ArrayList<>(ParameterSpace.defaults(DEFAULTS, law, false));
        p.add(ParameterSpace.muscleStrength(DEFAULTS));
        ObjectNode base = ModelConfigs.loader().defaultsTree();
        ConfigLoader.set(base, "environment.law", TextNode.valueOf(law.name()));
        return new ParameterSpace(base, p);
    }

    /** Checks one run; returns 1 if it completed, 0 if it stopped with a named reason. */
    private static int check(String what, WormConfig cfg, double seconds) {
        MeasuredRun.Result r = MeasuredRun.run(cfg, new MeasuredRun.Plan(seconds, 0, 10, 0));
        if (!r.complete()) {
            String m = r.recording().failure().getMessage();
            assertTrue(m.matches("simulation failed at t = [0-9.]+ s: .*(segment S|joint J|step|solver).*"), what + ": " + m);
            System.out.println("stopped with a reason: " + what + ": " + m);
            return 0;
        }
        for (SkeletonFrame f : r.recording().frames()) {
            for (int k = 0; k < f.spine().size(); k++) {
                double d = Math.hypot(f.spine().x(k), f.spine().y(k));
                assertTrue(Double.isFinite(d) && d < 1000 + MAX_SPEED_UM_PER_S * f.timeS(), what + " frame " + f.index());
            }
        }
        double speed = r.features().meanSpeedUmPerS();
        assertTrue(speed >= 0 && speed < MAX_SPEED_UM_PER_S, what + ": centroid speed " + speed);
        return 1;
    }

    /**
     * For each agar law: the 2⁷ corners of the seven physical parameters (CPG period and wavelength,
     * muscle strength, cuticle stiffness, damping, the agar's two coefficients) with the weight knots
     * all at 1 (full drive at every joint, the hardest case for the joint law; no drive leaves only
     * passive springs), plus 64 random points of the whole 12-dimensional box; 30 s each on the
     * planar engine.
     */
    @ParameterizedTest
    @EnumSource(AgarLaw.class)
    void everyCornerAndRandomPointOfTheDefaultBoxCompletesBoundedOrFailsWithAReason(AgarLaw law) {
        ParameterSpace s = space(law);
        List<double[]> points = new ArrayList<>();
        List<String> keys = s.parameters().stream().map(FreeParameter::key).toList();
        int[] physical = IntStream.range(0, keys.size()).filter(i -> !keys.get(i).contains("@")).toArray();
        assertEquals(7, physical.length);
        for (int corner = 0; corner < 1 << physical.length; corner++) {
            double[] u = new double[keys.size()];
            java.util.Arrays.fill(u, 1);
            for (int b = 0; b < physical.length; b++) {
                u[physical[b]] = (corner >> b) & 1;
            }
            points.add(u);
        }
        Random rnd = new Random(20261215);
        for (int i = 0; i < 64; i++) {
            double[] u = new double[keys.size()];
            for (int d = 0; d < u.length; d++) {
                u[d] = rnd.nextDouble();
            }
            points.add(u);
        }
        int completed = points.parallelStream().mapToInt(u -> check(s.values(u).toString(), s.config(u), 30)).sum();
        System.out.println("default box, planar, " + law + ": " + completed + " of " + points.size() + " runs completed");
    }

    /**
     * The 2⁵ corners of the joint law and the film (muscle strength, cuticle stiffness, damping,
     * lateral and axial drag; full drive at every joint, the rest as the defaults) on the 3D engine
     * at its default step, 5 s each.
     */
    @Test
    void theJointLawAndFilmCornersOnTheThreeDimensionalEngineCompleteBoundedOrFailWithAReason() {
        ParameterSpace s = space(AgarLaw.VISCOUS);
        List<String> keys = s.parameters().stream().map(FreeParameter::key).toList();
        int[] dims = {keys.indexOf("muscles.fMaxNm"), keys.indexOf("muscles.cuticleStiffnessNmPerRad"),
            keys.indexOf("muscles.dampingNmsPerRad"), keys.indexOf("environment.film.lateralDragNsPerM2"),
            keys.indexOf("environment.film.axialDragNsPerM2")};
        double[] start = s.start();
        List<double[]> points = new ArrayList<>();
        for (int corner = 0; corner < 1 << dims.length; corner++) {
            double[] u = start.clone();
            for (int i = 0; i < keys.size(); i++) {
                if (keys.get(i).contains("@")) {
                    u[i] = 1;
                }
            }
            for (int b = 0; b < dims.length; b++) {
                u[dims[b]] = (corner >> b) & 1;
            }
            points.add(u);
        }
        Numerics ode = ModelConfigs.loader().load(null, Engine.ODE_3D, null, List.of()).numerics();
        int completed = points.parallelStream().mapToInt(u -> check(s.values(u).toString(),
                s.config(u).withNumerics(ode), 5)).sum();
        System.out.println("joint-law and film corners, 3D: " + completed + " of " + points.size() + " runs completed");
    }
}
