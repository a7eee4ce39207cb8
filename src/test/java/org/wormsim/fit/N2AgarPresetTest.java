package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.ModelConfigs;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The n2-agar preset crawls like the real worm it was fitted to: the forward stretch of the
 * Broekmans clip S1 (frames 0–180), analysed exactly as scripts/fit-n2-agar.sh does, against the
 * preset simulated for 30 s (the fit used 20 s runs) and recorded at the clip's 32 frames/s.
 */
class N2AgarPresetTest {
    @TempDir
    Path dir;

    private static double groupSd(ClipFeatures f, int from, int to) {
        double s = 0;
        for (int j = from; j <= to; j++) {
            s += f.bendStats(j).sd();
        }
        return s / (to - from + 1);
    }

    @Test
    void matchesTheForwardStretchOfS1AndThePublishedSpeed() {
        SkeletonSeries real = ClipPipeline.run(dir, Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi"),
                ClipPipeline.settings("input.roi=25,61,691,515", "input.frames=\"0:180\"", "stage.mode=on"),
                ClipPipeline.table1());
        ClipFeatures target = FeatureExtractor.extract(real);

        var preset = ModelConfigs.loader().load("n2-agar", null, List.of());
        ClipFeatures sim = MeasuredRun.run(preset, new MeasuredRun.Plan(30, 5, real.fps(), 0)).features();
        String report = String.format(java.util.Locale.ROOT, "sim %.3f Hz %.3f L %.2f %% %.1f um/s; real %.3f Hz %.3f L %.2f %%",
                sim.frequencyHz(), sim.wavelengthBodyLengths(), sim.amplitudePercent(), sim.meanForwardSpeedUmPerS(),
                target.frequencyHz(), target.wavelengthBodyLengths(), target.amplitudePercent());
        assertEquals(target.frequencyHz(), sim.frequencyHz(), 0.10 * target.frequencyHz(), report);
        assertEquals(target.wavelengthBodyLengths(), sim.wavelengthBodyLengths(), 0.10 * target.wavelengthBodyLengths(), report);
        assertEquals(target.amplitudePercent(), sim.amplitudePercent(), 0.15 * target.amplitudePercent(), report);
        System.out.println("N2AgarPresetTest: " + report);
        for (int[] g : new int[][] {{1, 6}, {7, 12}, {13, 18}, {19, 24}}) {
            double t = groupSd(target, g[0], g[1]);
            System.out.printf(java.util.Locale.ROOT, "N2AgarPresetTest: bend sd J%d-%d %+.0f %%%n", g[0], g[1],
                    100 * (groupSd(sim, g[0], g[1]) / t - 1));
            assertEquals(t, groupSd(sim, g[0], g[1]), 0.25 * t, "bend sd of joints " + g[0] + "-" + g[1] + "; " + report);
        }
        assertTrue(sim.meanForwardSpeedUmPerS() >= 104 && sim.meanForwardSpeedUmPerS() <= 180, report);
    }
}
