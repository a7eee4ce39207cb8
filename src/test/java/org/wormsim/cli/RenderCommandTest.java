package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;

class RenderCommandTest {
    @Test
    void badSizeIsAUsageError(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1", "--size", "10x10", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("size must be WxH"), r.err());
    }

    @Test
    void nonPositiveFrameRateIsAUsageError(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1", "--fps", "0", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("must be > 0"), r.err());
    }

    @Test
    void unsupportedVideoExtensionIsOneLine(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", dir.resolve("c.gif").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("'.gif'"), r.err());
    }

    @Test
    void oddVideoSizeIsRefusedBeforeSimulating(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "65x48", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("even"), r.err());
    }

    @Test
    void renderWritesClipFramesAndPixelGroundTruth(@TempDir Path dir) throws Exception {
        org.wormsim.TestEnvironment.require(glAvailable(), "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        Path clip = dir.resolve("worm.mkv");
        CliRun r = CliRun.of("render", "--seconds", "1", "--fps", "5", "--size", "320x240", "--um-per-px", "6",
                "--out", clip.toString(), "--frames-dir", dir.resolve("frames").toString(), "--drift",
                "--set", "numerics.engine=PLANAR");
        assertEquals(0, r.exit(), r.err());
        assertTrue(Files.size(clip) > 0);
        try (var pngs = Files.list(dir.resolve("frames"))) {
            assertEquals(6, pngs.filter(p -> p.toString().endsWith(".png")).count());
        }
        SkeletonSeries truth = SkeletonFile.read(dir.resolve("worm.skeleton.csv"));
        assertEquals(LengthUnit.PX, truth.unit());
        assertEquals(6, truth.okCount());
        assertEquals("6.00000", truth.provenance().get("um_per_px"));
        assertEquals("true", truth.provenance().get("drift"));
        String wcon = Files.readString(dir.resolve("worm.wcon"));
        assertTrue(wcon.contains("\"um_per_px\"") && wcon.contains("\"pixels\""), wcon.substring(0, 200));
        assertTrue(r.out().contains("6 frames 320x240"), r.out());
    }

    @Test
    void frameRateAboveThePhysicsStepRateIsOneLineNamingTheRange(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1", "--fps", "1e9", "--out", dir.resolve("c.mkv").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().startsWith("wormsim: --fps: must be > 0 and <= 400 (one frame per physics step of 2.5 ms)"),
                r.err());
    }

    @Test
    void hugeDurationIsOneLineNamingTheRange(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1e308", "--out", dir.resolve("c.mkv").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().startsWith("wormsim: --seconds: must be > 0 and <= 86400"), r.err());
    }

    @Test
    void moreFramesThanAClipMayHaveIsOneLine(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "3000", "--fps", "100", "--out", dir.resolve("c.mkv").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("would make 300001 frames, more than the 100000"), r.err());
        assertEquals(0, dir.toFile().list().length, "nothing written");
    }

    @Test
    void videoUnderAFileIsOneLine(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("plain"), "x");
        CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", file.resolve("c.mkv").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().startsWith("wormsim: " + file.resolve("c.mkv") + ": cannot write the video there"), r.err());
    }

    @Test
    void framesDirThatIsAFileOrUnderAFileIsOneLine(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("plain"), "x");
        for (Path frames : new Path[] {file, file.resolve("frames")}) {
            CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", dir.resolve("c.mkv").toString(),
                    "--frames-dir", frames.toString());
            assertEquals(2, r.exit(), r.err());
            assertEquals(1, r.errLines(), r.err());
            assertTrue(r.err().startsWith("wormsim: --frames-dir " + frames + ": "), r.err());
        }
        assertFalse(Files.exists(dir.resolve("c.mkv")));
    }

    /** FFmpeg drops a write that fails for want of space without an error: the clip must not appear cut short. */
    @Test
    void aClipThatFillsTheDiskIsRefusedNotLeftCutShort(@TempDir Path dir) throws Exception {
        org.wormsim.TestEnvironment.require(glAvailable(), "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        try (org.wormsim.Faults faults = new org.wormsim.Faults()) {
            Path full = faults.smallFileSystem(dir.resolve("full"), 64);
            CliRun r = CliRun.of("render", "--seconds", "2", "--size", "640x480", "--out", full.resolve("c.mkv").toString());
            assertEquals(2, r.exit(), r.err());
            assertEquals(1, r.errLines(), r.err());
            assertTrue(r.err().contains(full.resolve("c.mkv") + ": no space left on device"), r.err());
            try (var left = Files.list(full)) {
                assertEquals(List.of(), left.toList(), "no clip, no ground truth, no partial file");
            }
        }
    }

    @Test
    void outputsInAReadOnlyFolderAreOneLine(@TempDir Path dir) throws Exception {
        try (org.wormsim.Faults faults = new org.wormsim.Faults()) {
            Path ro = faults.readOnlyFolder(dir.resolve("ro"));
            CliRun video = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", ro.resolve("c.mkv").toString());
            assertEquals(2, video.exit(), video.err());
            assertEquals(1, video.errLines(), video.err());
            assertTrue(video.err().contains("read-only file system") || video.err().contains("permission denied"),
                    video.err());
            CliRun frames = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", dir.resolve("c.mkv").toString(),
                    "--frames-dir", ro.resolve("frames").toString());
            assertEquals(2, frames.exit(), frames.err());
            assertEquals(1, frames.errLines(), frames.err());
            assertTrue(frames.err().startsWith("wormsim: --frames-dir " + ro.resolve("frames")), frames.err());
        }
    }

    @Test
    void reRenderReplacesTheFramesFolderWholeAndMatroskaBytesRepeat(@TempDir Path dir) throws Exception {
        org.wormsim.TestEnvironment.require(glAvailable(), "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        Path frames = dir.resolve("frames");
        byte[][] clips = new byte[2][];
        for (int run = 0; run < 2; run++) {
            Path clip = dir.resolve(run + ".mkv");
            CliRun r = CliRun.of("render", "--seconds", run == 0 ? "1" : "0.4", "--fps", "5", "--size", "96x64",
                    "--um-per-px", "16", "--out", clip.toString(), "--frames-dir", frames.toString());
            assertEquals(0, r.exit(), r.err());
            if (run == 0) {
                assertEquals(7, Files.list(frames).count(), "6 PNGs and the marker");
                Thread.sleep(1100);
            }
        }
        try (var files = Files.list(frames)) {
            assertEquals(java.util.List.of("frame_00000.png", "frame_00001.png", "frame_00002.png", "frames.json"),
                    files.map(p -> p.getFileName().toString()).sorted().toList());
        }
        for (int run = 0; run < 2; run++) {
            CliRun r = CliRun.of("render", "--seconds", "0.4", "--fps", "5", "--size", "96x64", "--um-per-px", "16",
                    "--out", dir.resolve("same" + run + ".mkv").toString());
            assertEquals(0, r.exit(), r.err());
            clips[run] = Files.readAllBytes(dir.resolve("same" + run + ".mkv"));
        }
        assertTrue(java.util.Arrays.equals(clips[0], clips[1]), "two renders of the same clip differ");
    }

    /** Whether this machine has offscreen OpenGL (Mesa's OSMesa or a GPU). */
    static boolean glAvailable() {
        try {
            org.wormsim.render.GlBackend.forOffscreen();
            return true;
        } catch (org.wormsim.render.GlUnavailableException e) {
            return false;
        }
    }

    @Test
    void benchRenderAndViewAreRegistered() {
        assertEquals(0, CliRun.of("bench", "render", "--help").exit());
        assertEquals(0, CliRun.of("view", "--help").exit());
        assertEquals(2, CliRun.of("bench", "render", "--frames", "0").exit());
    }
}
