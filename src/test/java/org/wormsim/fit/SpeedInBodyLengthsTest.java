package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * A clip in pixels has no speed in µm/s, but its speed in body lengths per second needs no pixel
 * size: the target offers it, and it is the µm speed over the µm length at any pixel size.
 */
class SpeedInBodyLengthsTest {
    @TempDir
    static Path dir;
    private static SkeletonSeries um;
    private static ClipFeatures truth;

    @BeforeAll
    static void crawl() {
        um = MeasuredRun.run(ModelConfigs.defaults(), new MeasuredRun.Plan(12, 2, 20, 0)).measured();
        truth = FeatureExtractor.extract(um);
    }

    private static Path write(String name, LengthUnit unit, double pxPerUm, String frame) throws Exception {
        List<SkeletonFrame> frames = new ArrayList<>();
        for (SkeletonFrame f : um.frames()) {
            frames.add(f.hasLine() ? new SkeletonFrame(f.index(), f.timeS(), f.status(), f.spine().scaled(pxPerUm)) : f);
        }
        Path p = dir.resolve(name + SkeletonFile.SUFFIX);
        SkeletonFile.write(p, new SkeletonSeries(unit, um.points(), um.fps(), um.segmentation(),
                Map.of("frame_of_reference", frame), frames));
        return p;
    }

    private static Target target(Path p) {
        return Targets.load(Targets.Spec.of(p, null));
    }

    @Test
    void aPixelClipOnThePlateOffersItsSpeedInBodyLengthsPerSecond() throws Exception {
        double expected = truth.meanForwardSpeedUmPerS() / truth.stats().get("length_um").mean();
        assertTrue(expected > 0.05, "the default worm crawls: " + expected + " L/s");
        for (double pxPerUm : new double[] {0.37, 2.5}) {
            Target t = target(write("px" + pxPerUm, LengthUnit.PX, pxPerUm, "plate (stage-compensated)"));
            assertFalse(t.goals().containsKey(Feature.SPEED), "no µm/s without a pixel size");
            assertEquals(expected, t.goals().get(Feature.SPEED_L).values()[0], 1e-3 * expected, "at " + pxPerUm + " px/µm");
        }
    }

    @Test
    void aClipInMicronsIsComparedInMicronsPerSecondAndACameraFrameInNeither() throws Exception {
        Target inUm = target(write("um", LengthUnit.UM, 1, "plate (simulated)"));
        assertTrue(inUm.goals().containsKey(Feature.SPEED));
        assertFalse(inUm.goals().containsKey(Feature.SPEED_L), "speed counted once");
        Target camera = target(write("camera", LengthUnit.PX, 1, "camera"));
        assertFalse(camera.goals().containsKey(Feature.SPEED) || camera.goals().containsKey(Feature.SPEED_L));
        assertTrue(camera.unusable().get(Feature.SPEED_L).contains("camera's frame"), camera.unusable().toString());
    }
}
