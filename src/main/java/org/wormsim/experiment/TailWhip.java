package org.wormsim.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.model.Body;
import org.wormsim.model.Environment;
import org.wormsim.model.Friction;
import org.wormsim.model.WormConfig;
import org.wormsim.report.Plots;

/**
 * "With uniform weights the model whips its tail: the physical wavelength shortens toward the tail
 * and inertia builds up; tapering the rear weights removes that." Runs the paper's weights and
 * uniform weights, each also with 100× the inertia at unchanged loads (body mass ×100, gravity
 * ÷100, so every normal and friction force stays the same): if inertia built up a whip, a hundred
 * times more of it would change the tail's bend. And both again at the friction ratio measured on
 * agar (10 instead of 100), to show what holds the tail straight.
 */
final class TailWhip implements Experiment {
    static final double INERTIA_FACTOR = 100;
    /** The lateral:axial ratio of the drag coefficients measured on agar (Shen et al. 2012, docs/MODEL.md). */
    static final double RATIO_ON_AGAR = 10;

    @Override
    public String name() {
        return "tail-whip";
    }

    @Override
    public String claim() {
        return "uniform CPG weights make the tail whip (inertia builds up); the tapered weights prevent it";
    }

    @Override
    public List<Variant> variants(WormConfig base) {
        WormConfig uniform = withWeights(base, Collections.nCopies(base.body().jointCount(), 1.0));
        List<Variant> v = new ArrayList<>();
        v.add(new Variant("paper weights", Map.of("uniform", 0.0, "inertia_factor", 1.0), base));
        v.add(new Variant("uniform weights", Map.of("uniform", 1.0, "inertia_factor", 1.0), uniform));
        v.add(new Variant("paper weights, inertia x100", Map.of("uniform", 0.0, "inertia_factor", INERTIA_FACTOR),
                heavier(base)));
        v.add(new Variant("uniform weights, inertia x100", Map.of("uniform", 1.0, "inertia_factor", INERTIA_FACTOR),
                heavier(uniform)));
        double axial = base.environment().friction().axial();
        Friction ten = new Friction(axial, RATIO_ON_AGAR * axial);
        v.add(new Variant("paper weights, friction ratio 10", Map.of("uniform", 0.0, "friction_ratio", RATIO_ON_AGAR),
                base.withFriction(ten)));
        v.add(new Variant("uniform weights, friction ratio 10", Map.of("uniform", 1.0, "friction_ratio", RATIO_ON_AGAR),
                uniform.withFriction(ten)));
        return v;
    }

    private static WormConfig withWeights(WormConfig c, List<Double> w) {
        return new WormConfig(c.body(), c.muscles(), c.environment(), c.cpg().withWeights(w), c.numerics());
    }

    /** Mass ×100 and gravity ÷100: inertia ×100, every weight (normal force) unchanged. */
    private static WormConfig heavier(WormConfig c) {
        Body b = new Body(c.body().massKg() * INERTIA_FACTOR, c.body().segments());
        Environment e = c.environment().withGravity(c.environment().gravityMPerS2() / INERTIA_FACTOR);
        return new WormConfig(b, c.muscles(), e, c.cpg(), c.numerics());
    }

    @Override
    public Map<String, Double> analyse(List<Outcome> o, Path dir) throws IOException {
        List<Plots.Series> s = new ArrayList<>();
        for (Outcome x : o) {
            if (!x.ok()) {
                continue;
            }
            int n = x.features().jointCount();
            double[] bend = new double[n];
            for (int j = 1; j <= n; j++) {
                bend[j - 1] = x.features().meanAbsBendRad(j);
            }
            s.add(new Plots.Series(x.variant().label(), x.features().jointPositions(), bend));
        }
        Plots.lines("Mean |bend| per joint", "position of joint along the body (head 0 → tail 1)", "mean |bend| (rad)", s,
                false, dir.resolve("bend_per_joint.png"));
        Outcome paper = o.get(0);
        Outcome uniform = o.get(1);
        Map<String, Double> f = new LinkedHashMap<>();
        f.put("paper_tail_bend_rad", paper.meanAbsBend(19, 24));
        f.put("uniform_tail_bend_rad", uniform.meanAbsBend(19, 24));
        f.put("paper_tail_to_mid", paper.tailToMidBend());
        f.put("uniform_tail_to_mid", uniform.tailToMidBend());
        int last = paper.features().jointCount();
        f.put("paper_last_joint_bend_rad", paper.features().meanAbsBendRad(last));
        f.put("uniform_last_joint_bend_rad", uniform.features().meanAbsBendRad(last));
        f.put("inertia_x100_change_in_uniform_last_joint_bend_pct",
                100 * (o.get(3).features().meanAbsBendRad(last) / uniform.features().meanAbsBendRad(last) - 1));
        f.put("uniform_tail_angvel_sd_rad_per_s", meanAngvelSd(uniform, 19, 24));
        f.put("uniform_mid_angvel_sd_rad_per_s", meanAngvelSd(uniform, 4, 10));
        f.put("inertia_x100_change_in_uniform_tail_bend_pct",
                100 * (o.get(3).meanAbsBend(19, 24) / uniform.meanAbsBend(19, 24) - 1));
        f.put("inertia_x100_change_in_paper_speed_pct",
                100 * (o.get(2).features().meanForwardSpeedUmPerS() / paper.features().meanForwardSpeedUmPerS() - 1));
        f.put("ratio10_paper_tail_to_mid", o.get(4).tailToMidBend());
        f.put("ratio10_uniform_tail_to_mid", o.get(5).tailToMidBend());
        return f;
    }

    private static double meanAngvelSd(Outcome x, int from, int to) {
        double s = 0;
        for (int j = from; j <= to; j++) {
            s += x.features().angularVelocityStats(j).sd();
        }
        return s / (to - from + 1);
    }
}
