package org.wormsim.video;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import org.bytedeco.ffmpeg.global.avutil;
import org.bytedeco.javacv.FFmpegFrameGrabber;
import org.bytedeco.javacv.Frame;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class VideoSinkTest {
    private static byte[] frame(int w, int h, int k) {
        byte[] p = new byte[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                p[y * w + x] = (byte) (x >= 10 + 4 * k && x < 30 + 4 * k && y > 20 && y < 40 ? 40 : 200);
            }
        }
        return p;
    }

    @ParameterizedTest
    @ValueSource(strings = {"clip.mp4", "clip.avi", "clip.mkv"})
    void writtenClipDecodesToTheSameFramesAndGreys(String name, @TempDir Path dir) throws Exception {
        Path out = dir.resolve(name);
        try (VideoSink v = new VideoSink(out, 96, 64, 5)) {
            for (int k = 0; k < 8; k++) {
                v.write(frame(96, 64, k));
            }
        }
        assertTrue(Files.size(out) > 0);
        try (FFmpegFrameGrabber g = new FFmpegFrameGrabber(out.toFile())) {
            g.setPixelFormat(avutil.AV_PIX_FMT_GRAY8);
            g.start();
            assertEquals(96, g.getImageWidth());
            assertEquals(64, g.getImageHeight());
            int n = 0;
            Frame f;
            while ((f = g.grabImage()) != null) {
                ByteBuffer b = (ByteBuffer) f.image[0];
                int dark = b.get(30 * f.imageStride + 20 + 4 * n) & 0xff;
                int light = b.get(5 * f.imageStride + 5) & 0xff;
                assertTrue(dark < 80 && light > 170, name + " frame " + n + ": dark " + dark + ", light " + light);
                n++;
            }
            assertEquals(8, n, "frames decoded");
        }
    }

    @Test
    void unknownExtensionIsRefusedWithItsName(@TempDir Path dir) {
        IOException e = assertThrows(IOException.class, () -> new VideoSink(dir.resolve("c.gif"), 64, 48, 5));
        assertTrue(e.getMessage().contains(".gif"), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"clip.mp4", "clip.avi", "clip.mkv"})
    void sameFramesGiveTheSameBytes(String name, @TempDir Path dir) throws Exception {
        byte[][] clips = new byte[2][];
        for (int run = 0; run < 2; run++) {
            Path out = dir.resolve(run + name);
            try (VideoSink v = new VideoSink(out, 96, 64, 5)) {
                for (int k = 0; k < 8; k++) {
                    v.write(frame(96, 64, k));
                }
            }
            clips[run] = Files.readAllBytes(out);
            if (run == 0) {
                Thread.sleep(1100); // a creation time in seconds would differ
            }
        }
        assertTrue(java.util.Arrays.equals(clips[0], clips[1]), name + " differs between two runs");
    }

    @Test
    void aTargetUnderAFileIsOneLineNamingIt(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("plain.txt"), "x");
        org.wormsim.base.InputException e = assertThrows(org.wormsim.base.InputException.class,
                () -> new VideoSink(file.resolve("c.mkv"), 64, 48, 5));
        assertTrue(e.getMessage().startsWith(file.resolve("c.mkv") + ": cannot write the video there"), e.getMessage());
    }

    @Test
    void aTargetThatIsAFolderIsRefusedBeforeEncoding(@TempDir Path dir) throws Exception {
        Path folder = Files.createDirectory(dir.resolve("c.mkv"));
        org.wormsim.base.InputException e = assertThrows(org.wormsim.base.InputException.class,
                () -> new VideoSink(folder, 64, 48, 5));
        assertTrue(e.getMessage().contains("is a folder"), e.getMessage());
    }
}
