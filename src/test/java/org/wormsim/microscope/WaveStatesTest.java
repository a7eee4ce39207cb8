package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.clip.HeadTagging;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.Motion;
import org.wormsim.features.MotionSource;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.StageLog;
import org.wormsim.model.WormConfig;
import org.wormsim.render.GlAssumptions;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * A tracking microscope keeps the worm centred, so in its images the centroid says nothing of
 * where the worm goes. The worm crawls forward, reverses at 8 s and crawls back; the truth is the
 * same run's states measured on the plate (the simulation's own skeletons, whose travel is known).
 * Analysed without stage motion, the clip's states come from the body wave; with the rig's stage
 * log beside it, from the centroid on the plate again.
 */
class WaveStatesTest {
    private static final double SECONDS = 16;
    private static final double FPS = 10;
    private static final double UM_PER_PX = 4;

    @TempDir
    static Path dir;
    private static Path clip;
    private static SkeletonSeries pixels;
    private static List<SkeletonFrame> plate;
    private static ClipFeatures truth;

    @BeforeAll
    static void renderAFollowedWormThatReverses() throws Exception {
        GlAssumptions.assumeOffscreenGl();
        WormConfig cfg = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR", "cpg.reversals=[8]"));
        clip = dir.resolve("follow.avi");
        pixels = SyntheticClips.render(new MicroscopeClip.Settings(SECONDS, FPS, 640, 480, UM_PER_PX, Camera.FOLLOW, 7,
                Appearance.standard()), clip, cfg);
        plate = MeasuredRun.run(cfg, new MeasuredRun.Plan(SECONDS + 1 / FPS, 1e-6, FPS, 0)).recording().frames();
        truth = FeatureExtractor.extract(new SkeletonSeries(LengthUnit.UM, 26, FPS, "simulated joints",
                java.util.Map.of("frame_of_reference", "plate (simulated)"), plate));
        assertEquals(MotionSource.CENTROID, truth.motionSource());
    }

    private static ClipFeatures analysed(String name, String... settings) throws Exception {
        Path bodies = dir.resolve(name);
        List<String> sets = new java.util.ArrayList<>(List.of("input.fps=" + FPS));
        sets.addAll(List.of(settings));
        ClipPipeline.analyze(clip, bodies, ClipPipeline.settings(sets.toArray(String[]::new)));
        Path body = bodies.resolve("follow" + CentreLineFile.SUFFIX);
        new HeadTagging().manual(body, pixels.frames().get(0).spine().x(0), pixels.frames().get(0).spine().y(0), 0);
        return FeatureExtractor.extract(ClipPipeline.skeletonize(bodies, ClipPipeline.table1(), dir.resolve(name + "-sk")));
    }

    /** Frames the truth calls forward or backward, how many the clip calls the same, and how many it calls paused. */
    private static int[] agreement(ClipFeatures seen, String label) {
        int moving = 0;
        int agree = 0;
        int paused = 0;
        int n = Math.min(seen.motion().size(), truth.motion().size());
        for (int i = 0; i < n; i++) {
            Motion want = truth.motion().get(i);
            if (want == Motion.FORWARD || want == Motion.BACKWARD) {
                moving++;
                agree += seen.motion().get(i) == want ? 1 : 0;
                paused += seen.motion().get(i) == Motion.PAUSED ? 1 : 0;
            }
        }
        System.out.printf(Locale.ROOT, "followed worm, %s: %d of %d moving frames as on the plate (%.1f %%), %d paused%n",
                label, agree, moving, 100.0 * agree / moving, paused);
        assertTrue(moving > 0.7 * n, "the truth moves on most frames: " + moving + " of " + n);
        return new int[] {moving, agree, paused};
    }

    @Test
    void withoutStageMotionTheStatesComeFromTheWaveAndMatchThePlatesTruth() throws Exception {
        ClipFeatures seen = analysed("no-stage", "stage.mode=off");
        assertEquals(MotionSource.BODY_WAVE, seen.motionSource());
        int[] a = agreement(seen, "states from the wave");
        assertTrue(a[1] >= 0.9 * a[0], a[1] + " of " + a[0]);
        assertEquals(0, a[2], "paused while the wave travels");
        assertTrue(Double.isNaN(seen.meanForwardSpeedUmPerS()), "speed unknown");
    }

    @Test
    void withTheRigsStageLogBesideItTheStatesComeFromThePlate() throws Exception {
        StringBuilder log = new StringBuilder("frame,x_px,y_px\n");
        for (int i = 0; i < pixels.frames().size(); i++) {
            SkeletonFrame px = pixels.frames().get(i);
            SkeletonFrame um = plate.get(i);
            log.append(String.format(Locale.ROOT, "%d,%.4f,%.4f%n", px.index(), um.spine().x(0) / UM_PER_PX - px.spine().x(0),
                    -um.spine().y(0) / UM_PER_PX - px.spine().y(0)));
        }
        Files.writeString(clip.resolveSibling("follow" + StageLog.SUFFIX), log);
        try {
            ClipFeatures seen = analysed("stage-log");
            assertEquals(MotionSource.CENTROID, seen.motionSource());
            int[] a = agreement(seen, "stage log");
            assertTrue(a[1] >= 0.9 * a[0], a[1] + " of " + a[0]);
            assertTrue(seen.meanForwardSpeedUmPerS() != 0 && Double.isFinite(seen.meanForwardSpeedUmPerS()));
        } finally {
            Files.delete(clip.resolveSibling("follow" + StageLog.SUFFIX));
        }
    }
}
