package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.FramesManifest;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodyState;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.ProgressListener;

/** The outputs of a render as a reader sees them while it runs, after it, and after it failed. */
class ClipWriterTest {
    private static final int W = 64;
    private static final int H = 48;
    private final WormConfig config = ModelConfigs.defaults();

    private static MicroscopeClip.Settings settings(double seconds) {
        return new MicroscopeClip.Settings(seconds, 5, W, H, 20, Camera.FIXED, 1, Appearance.standard());
    }

    /** A renderer drawing plain agar that, before each frame, lets {@code probe} look at the disk. */
    private static TopDownRenderer.Factory probing(Runnable probe) {
        return (body, w, h, seed, look) -> new TopDownRenderer() {
            @Override
            public GrayImage render(List<BodyState> states, TopDownView view) {
                probe.run();
                byte[] p = new byte[w * h];
                Arrays.fill(p, (byte) 200);
                return GrayImage.of(w, h, p);
            }

            @Override
            public void close() {
            }
        };
    }

    private static List<String> listing(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private MicroscopeClip.Result write(Path dir, Path frames, double seconds, Runnable probe) throws IOException {
        return ClipWriter.write(config, settings(seconds), dir.resolve("clip.mkv"), frames, probing(probe),
                ProgressListener.NONE, ProgressListener.NONE);
    }

    @Test
    void whileRenderingOnlyHiddenStagingOutputsExist(@TempDir Path dir) throws IOException {
        Path frames = dir.resolve("frames");
        List<List<String>> seen = new ArrayList<>();
        write(dir, frames, 0.4, () -> seen.add(listing(dir)));
        assertEquals(3, seen.size());
        for (List<String> l : seen) {
            assertFalse(l.contains("frames") || l.contains("clip.mkv"), "visible while rendering: " + l);
            assertTrue(l.stream().anyMatch(n -> n.startsWith(".frames.partial-")), l.toString());
            assertTrue(l.contains(".clip.mkv.part.mkv"), l.toString());
        }
        assertEquals(List.of("frame_00000.png", "frame_00001.png", "frame_00002.png", FramesManifest.FILE),
                listing(frames));
        FramesManifest m = FramesManifest.in(frames).orElseThrow();
        assertEquals(3, m.frames());
        assertEquals(5.0, m.fps());
        assertEquals(W, m.width());
        assertTrue(listing(dir).stream().noneMatch(n -> n.startsWith(".")), "hidden leftovers: " + listing(dir));
    }

    @Test
    void reRenderKeepsTheOldFolderWholeUntilItReplacesIt(@TempDir Path dir) throws IOException {
        Path frames = dir.resolve("frames");
        write(dir, frames, 0.4, () -> { });
        Files.writeString(frames.resolve("frame_00050.png"), "from an older, longer render");
        List<String> before = listing(frames);
        List<List<String>> seen = new ArrayList<>();
        write(dir, frames, 0.2, () -> seen.add(listing(frames)));
        for (List<String> l : seen) {
            assertEquals(before, l, "the old folder while the new one is rendered");
        }
        assertEquals(List.of("frame_00000.png", "frame_00001.png", FramesManifest.FILE), listing(frames));
        assertEquals(2, FramesManifest.in(frames).orElseThrow().frames());
    }

    @Test
    void aRenderThatFailsLeavesNoFramesFolder(@TempDir Path dir) {
        Path frames = dir.resolve("frames");
        int[] drawn = {0};
        assertThrows(IllegalStateException.class, () -> write(dir, frames, 1.0, () -> {
            if (++drawn[0] == 3) {
                throw new IllegalStateException("renderer lost");
            }
        }));
        assertEquals(List.of(), listing(dir), "nothing left: no frames, no video, no staging");
    }

    @Test
    void aFolderOfOtherFilesIsNotReplaced(@TempDir Path dir) throws IOException {
        Path frames = Files.createDirectory(dir.resolve("photos"));
        Files.writeString(frames.resolve("holiday.jpg"), "mine");
        InputException e = assertThrows(InputException.class, () -> write(dir, frames, 0.2, () -> { }));
        assertTrue(e.getMessage().startsWith("--frames-dir " + frames + ": folder is not empty"), e.getMessage());
        assertEquals(List.of("holiday.jpg"), listing(frames));
        assertEquals(List.of("photos"), listing(dir));
    }

    @Test
    void aClipInsideTheFramesFolderIsRefused(@TempDir Path dir) {
        Path frames = dir.resolve("frames");
        InputException e = assertThrows(InputException.class, () -> ClipWriter.write(config, settings(0.2),
                frames.resolve("clip.mkv"), frames, probing(() -> { }), ProgressListener.NONE, ProgressListener.NONE));
        assertTrue(e.getMessage().contains("lies inside --frames-dir"), e.getMessage());
        assertEquals(List.of(), listing(dir));
    }

    @Test
    void tooManyFramesAreRefusedNamingBothOptions() {
        InputException e = assertThrows(InputException.class,
                () -> ClipWriter.checkOptions(30_000, 5, 4, config.numerics()));
        assertTrue(e.getMessage().startsWith("--seconds 30000 at --fps 5: would make 150001 frames, more than the 100000"),
                e.getMessage());
    }
}
