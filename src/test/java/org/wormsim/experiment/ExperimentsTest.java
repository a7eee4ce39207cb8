package org.wormsim.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.sim.ProgressListener;

/**
 * The paper's claims as experiments (docs/VALIDATION.md), run exactly as {@code wormsim experiment}
 * runs them, and checked against what the physics predicts.
 */
class ExperimentsTest {
    private static final WormConfig PAPER = ModelConfigs.loader().load("paper", null, java.util.List.of());
    private static final MeasuredRun.Plan PLAN = new MeasuredRun.Plan(30, 6.6, 25, 0);

    @TempDir
    Path dir;

    private Map<String, Double> run(Experiment e) throws Exception {
        Map<String, Double> f = ExperimentOutput.run(e, PAPER, PLAN, 2, dir, ProgressListener.NONE);
        assertTrue(Files.size(dir.resolve("results.csv")) > 0 && Files.exists(dir.resolve("findings.json")));
        assertTrue(Files.list(dir).anyMatch(p -> p.toString().endsWith(".png")), "plots written");
        return f;
    }

    /**
     * The clock advances the wave one joint per tick, so the body wave's frequency is 1/(λΔt) by
     * construction; the extractor measures a sinusoid's frequency within 1 % (docs/FEATURES.md).
     * Coulomb friction is rate-independent and the motion overdamped, so changing only the clock's
     * speed traces the same gait faster: distance per cycle (speed / frequency) and amplitude stay
     * the same. What breaks the invariance is the joints' relaxation lag, 2πf·b/(0.8 k_s) ≤ 0.11 rad
     * over the grid (f ≤ 0.71 Hz), a 1 − cos(0.11) = 0.6 % amplitude effect; 5 % is allowed for the
     * discrete ticks.
     */
    @Test
    void theCpgClockSetsTheFrequencyAndOnlyTheSpeedOfTheGait() throws Exception {
        Map<String, Double> f = run(new CpgTiming());
        assertTrue(f.get("worst_frequency_error_pct") < 1, "frequency off by " + f.get("worst_frequency_error_pct") + " %");
        for (double lambda : CpgTiming.WAVELENGTHS) {
            String k = "lambda_" + (int) lambda;
            double perCycleSlow = f.get(k + "_speed_um_per_s_at_dt_200") * 200;
            double perCycleFast = f.get(k + "_speed_um_per_s_at_dt_100") * 100;
            assertEquals(perCycleSlow, perCycleFast, 0.05 * perCycleSlow, k + ": distance per cycle");
            assertEquals(f.get(k + "_amplitude_pct_at_dt_200"), f.get(k + "_amplitude_pct_at_dt_100"),
                    0.05 * f.get(k + "_amplitude_pct_at_dt_200"), k + ": amplitude");
        }
        double[] wl = new double[CpgTiming.WAVELENGTHS.length];
        for (int l = 0; l < wl.length; l++) {
            wl[l] = f.get("lambda_" + (int) CpgTiming.WAVELENGTHS[l] + "_wavelength_body_lengths");
        }
        for (int l = 1; l < wl.length; l++) {
            assertTrue(wl[l] > wl[l - 1], "a longer CPG wavelength gives a longer body wave");
        }
    }

    /**
     * More lateral friction for the same muscles: the body sweeps less (amplitude falls) and bends
     * over a shorter stretch (wavelength falls); without anisotropy an undulation cannot push
     * (isotropic progress under a tenth of the best); beyond the paper's ratio the muscles stall.
     */
    @Test
    void theFrictionRatioShapesTheGaitAndThePapersRatioSitsNearAStall() throws Exception {
        Map<String, Double> f = run(new FrictionRatio());
        double best = 0;
        for (int i = 0; i < FrictionRatio.RATIOS.length; i++) {
            String k = "ratio_" + (int) FrictionRatio.RATIOS[i];
            best = Math.max(best, f.get(k + "_speed_um_per_s"));
            if (i > 0) {
                String p = "ratio_" + (int) FrictionRatio.RATIOS[i - 1];
                assertTrue(f.get(k + "_amplitude_pct") < f.get(p + "_amplitude_pct"), k + ": amplitude falls");
                assertTrue(f.get(k + "_wavelength_body_lengths") < f.get(p + "_wavelength_body_lengths"), k + ": wavelength falls");
            }
        }
        assertTrue(f.get("ratio_1_speed_um_per_s") < 0.1 * best, "isotropic friction barely propels");
        assertTrue(f.get("ratio_10_speed_um_per_s") > f.get("ratio_100_speed_um_per_s"), "the measured ratio is faster");
        assertTrue(f.get("ratio_200_speed_um_per_s") < 0.5 * f.get("ratio_100_speed_um_per_s"), "stall beyond the paper's ratio");
    }

    /**
     * Mean |θ| over a cycle of a joint with no load at all, driven quasi-statically by one side's
     * pair at activation w|sin φ|: the torque balance u(F_max + sθ) = 0.8 k_s θ + k_p gives
     * θ = (u F_max − k_p)/(0.8 k_s − u s) where u F_max &gt; k_p, else 0 (pressure holds it straight).
     */
    private static double unloadedMeanBend(double w) {
        var m = PAPER.muscles();
        double s = 0.5 * m.cuticleStiffnessNmPerRad() - m.fMaxNm() / m.thetaMaxRad();
        double sum = 0;
        int n = 100_000;
        for (int i = 0; i < n; i++) {
            double u = 2 * Math.cos(Math.toRadians(m.muscleAngleDeg())) * w * Math.abs(Math.sin(Math.PI * (i + 0.5) / n));
            double num = u * m.fMaxNm() - m.pressureNm();
            sum += num > 0 ? num / (0.8 * m.cuticleStiffnessNmPerRad() - u * s) : 0;
        }
        return sum / n;
    }

    /**
     * What the paper saw is reproduced at the tail tip, and its cause is not: with the taper the
     * last joint's pair (w = 0.1) never beats the pressure torque, so the tip stays straight; with
     * uniform weights it bends towards what an unloaded joint would, held back a little by the
     * friction on the tail segment. Inertia plays no part: the motion is overdamped, so 100× the
     * inertia may not make the tail bend more, and the posterior body never bends more than the
     * mid-body. Once lateral friction lets go of the tail (ratio 10), uniform weights bend the
     * whole posterior body almost like the mid-body, far more than the paper's weights.
     */
    @Test
    void uniformWeightsFlickTheTailTipStaticallyNotByInertia() throws Exception {
        Map<String, Double> f = run(new TailWhip());
        assertEquals(0, unloadedMeanBend(0.1), 0.0);
        double free = unloadedMeanBend(1);
        assertTrue(f.get("paper_last_joint_bend_rad") < 0.1 * free, "the taper keeps the tip straight");
        assertTrue(f.get("uniform_last_joint_bend_rad") > 0.5 * free && f.get("uniform_last_joint_bend_rad") <= free,
                "uniform weights bend the tip towards its unloaded bend " + free);
        assertTrue(Math.abs(f.get("inertia_x100_change_in_uniform_last_joint_bend_pct")) < 5, "the flick is not inertial");
        assertTrue(f.get("uniform_tail_bend_rad") > f.get("paper_tail_bend_rad"), "stronger tail muscles bend it more");
        assertTrue(f.get("uniform_tail_to_mid") < 1 && f.get("ratio10_uniform_tail_to_mid") < 1, "no whip: tail below mid-body");
        assertTrue(f.get("inertia_x100_change_in_uniform_tail_bend_pct") <= 0, "inertia does not build a whip");
        assertTrue(Math.abs(f.get("inertia_x100_change_in_paper_speed_pct")) < 2, "speed is not inertial");
        assertTrue(f.get("ratio10_uniform_tail_to_mid") > 2 * f.get("ratio10_paper_tail_to_mid"), "weights matter at ratio 10");
        List<String> lines = Files.readAllLines(dir.resolve("results.csv"));
        assertEquals(7, lines.size(), "six variants and a header");
    }
}
