package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.SkeletonFile;

/**
 * How well the analyzer measures the bend profile the fits compare (docs/FIT.md, "The objective"): a
 * fitted worm crawling on agar is rendered at the Broekmans clip's scale (5 µm/px, about 200 px a
 * body length, 32 frames/s, a following camera), analysed, tagged and cut into Table 1 skeletons, and
 * each joint's standard deviation of bend over the clip is compared with the ground truth's. The sum
 * over each group of six joints is within 10 % of the truth's (the figure docs/FIT.md quotes); the
 * single joints near the head are not, and their errors are printed: Table 1's second and third
 * pieces are 10 and 15 µm long, 2 and 3 px at this scale, so the angles at joints 2–4 say where
 * within a few pixels the analysed line bends, which the group's sum does not depend on.
 */
class AnalysedBendProfileTest {
    /** The six-joint groups' agreement with the truth that docs/FIT.md quotes. */
    private static final double GROUP = 0.10;

    @TempDir
    Path dir;

    private static void ok(String... args) {
        CliRun r = CliRun.of(args);
        assertEquals(0, r.exit(), String.join(" ", args) + ": " + r.err());
    }

    @ParameterizedTest(name = "{0}, light core {1}")
    @CsvSource({"n2, 0, 1", "n2-agar, 0.5, 3"})
    void eachGroupOfSixJointsBendsWithinTenPercentOfTheTruth(String preset, String core, String seed) throws Exception {
        org.wormsim.TestEnvironment.require(RenderCommandTest.glAvailable(), "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        Path clip = dir.resolve("crawl.avi");
        ok("render", "--preset", preset, "--seconds", "14", "--fps", "32", "--um-per-px", "5", "--size", "640x480",
                "--follow", "--core-width", core, "--seed", seed, "--out", clip.toString());
        ok("analyze", clip.toString(), "--stage-motion", "off", "--out", dir.resolve("body").toString());
        ok("tag", dir.resolve("body").toString(), "--auto");
        ok("skeletonize", dir.resolve("body").toString(), "--out", dir.resolve("sk").toString());
        ClipFeatures truth = FeatureExtractor.extract(SkeletonFile.read(dir.resolve("crawl.skeleton.csv")));
        ClipFeatures analysed = FeatureExtractor.extract(SkeletonFile.read(dir.resolve("sk/crawl.skeleton.csv")));
        int joints = truth.jointCount();
        assertEquals(24, joints);
        assertEquals(joints, analysed.jointCount());
        StringBuilder perJoint = new StringBuilder();
        for (int j = 1; j <= joints; j++) {
            perJoint.append(String.format(Locale.ROOT, " %+.0f", 100 * (analysed.bendStats(j).sd() / truth.bendStats(j).sd() - 1)));
        }
        List<String> groups = new ArrayList<>();
        for (int g = 0; g < joints / 6; g++) {
            double t = 0;
            double a = 0;
            for (int j = 6 * g + 1; j <= 6 * g + 6; j++) {
                t += truth.bendStats(j).sd();
                a += analysed.bendStats(j).sd();
            }
            groups.add(String.format(Locale.ROOT, "J%d-%d %+.0f %%", 6 * g + 1, 6 * g + 6, 100 * (a / t - 1)));
            assertTrue(t > 0.3, "the rendered worm bends its joints " + (6 * g + 1) + "-" + (6 * g + 6) + ": " + t + " rad");
            assertEquals(t, a, GROUP * t, "bend sd summed over joints " + (6 * g + 1) + "-" + (6 * g + 6));
        }
        System.out.println("AnalysedBendProfileTest: " + preset + " (light core " + core + "): bend sd, analysed against"
                + " the truth, per joint (%):" + perJoint + "; per group: " + String.join(", ", groups));
    }
}
