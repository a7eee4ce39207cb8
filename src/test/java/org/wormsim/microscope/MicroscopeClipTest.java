package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.GrayImage;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Body;
import org.wormsim.model.Engine;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.render.GlAssumptions;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.render.Regions;
import org.wormsim.render.WavePhysics;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

class MicroscopeClipTest {
    private final Body body = ModelConfigs.defaults().body();

    private static Simulation crawler(Body body) {
        return new Simulation(WavePhysics.wave(body, 0.35, 0.3, 0.65, 160, 0.01),
                (t, s) -> MuscleActivations.relaxed(body.jointCount()), new Numerics(Engine.PLANAR, 10, 10));
    }

    /** Collects the finished frames in memory. */
    private static final class Frames implements FrameSink {
        final List<GrayImage> frames = new ArrayList<>();
        boolean closed;

        @Override
        public void write(int index, GrayImage frame) {
            assertEquals(frames.size(), index, "frames arrive in order");
            frames.add(frame);
        }

        @Override
        public void close() {
            closed = true;
        }
    }

    @Test
    void driftingClipsGroundTruthLiesOnTheDarkWormInEveryFrame(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        Path clip = dir.resolve("clip.mkv");
        Frames sink = new Frames();
        var settings = new MicroscopeClip.Settings(2.0, 5, 480, 360, 4.0, true, 7);
        MicroscopeClip.Result r;
        try (Simulation sim = crawler(body)) {
            r = MicroscopeClip.render(sim, body, settings, clip, sink, OffscreenRenderer::open);
        }
        assertTrue(sink.closed);
        Files.createDirectories(Path.of("target", "render-test"));
        javax.imageio.ImageIO.write(sink.frames.get(5).toBufferedImage(), "png",
                Path.of("target", "render-test", "clip-frame-5.png").toFile());
        assertEquals(11, r.frames());
        assertEquals(11, sink.frames.size());
        SkeletonSeries truth = SkeletonFile.read(r.skeleton());
        assertEquals(LengthUnit.PX, truth.unit());
        assertEquals("4.00000", truth.provenance().get("um_per_px"));
        assertEquals(11, truth.okCount(), "whole worm in view in every frame");
        assertTrue(Files.readString(r.wcon()).contains("\"pixels\""));
        for (int k = 0; k < sink.frames.size(); k++) {
            GrayImage f = sink.frames.get(k);
            SkeletonFrame t = truth.frames().get(k);
            Regions.Region worm = Regions.largestDark(f, threshold(f));
            double[] box = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
            for (int i = 0; i < t.spine().size(); i++) {
                box[0] = Math.min(box[0], t.spine().x(i));
                box[1] = Math.min(box[1], t.spine().y(i));
                box[2] = Math.max(box[2], t.spine().x(i));
                box[3] = Math.max(box[3], t.spine().y(i));
            }
            // the dark body's box is the centre line's box widened by at most the body radius (10 px)
            String at = "frame " + k + ": worm box " + worm + " vs centre line box " + Arrays.toString(box);
            assertTrue(worm.minX() <= box[0] + 1 && worm.minX() >= box[0] - 11, at);
            assertTrue(worm.minY() <= box[1] + 1 && worm.minY() >= box[1] - 11, at);
            assertTrue(worm.maxX() >= box[2] - 1 && worm.maxX() <= box[2] + 11, at);
            assertTrue(worm.maxY() >= box[3] - 1 && worm.maxY() <= box[3] + 11, at);
            for (int i = 0; i < t.spine().size(); i += 5) {
                int px = (int) Math.round(t.spine().x(i));
                int py = (int) Math.round(t.spine().y(i));
                if (i > 0 && i < t.spine().size() - 1) {
                    assertTrue(f.get(px, py) < threshold(f), "frame " + k + " point " + i + " on the worm");
                }
            }
        }
        double moved = sink.frames.get(10) == null ? 0 : Math.abs(
                truth.frames().get(10).spine().x(0) - truth.frames().get(0).spine().x(0));
        assertTrue(moved > 40, "the worm crawls across the image: " + moved + " px");
    }

    @Test
    void sameSeedGivesTheSameFrames(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        var settings = new MicroscopeClip.Settings(0.4, 5, 160, 120, 10.0, true, 3);
        Frames a = new Frames();
        Frames b = new Frames();
        try (Simulation sim = crawler(body)) {
            MicroscopeClip.render(sim, body, settings, dir.resolve("a.mkv"), a, OffscreenRenderer::open);
        }
        try (Simulation sim = crawler(body)) {
            MicroscopeClip.render(sim, body, settings, dir.resolve("b.mkv"), b, OffscreenRenderer::open);
        }
        for (int k = 0; k < a.frames.size(); k++) {
            assertTrue(java.util.Arrays.equals(a.frames.get(k).toArray(), b.frames.get(k).toArray()), "frame " + k);
        }
        assertEquals(Files.readString(dir.resolve("a.skeleton.csv")), Files.readString(dir.resolve("b.skeleton.csv")));
    }

    /** Halfway between the worm's and the agar's typical grey. */
    private static int threshold(GrayImage f) {
        return 120;
    }
}
