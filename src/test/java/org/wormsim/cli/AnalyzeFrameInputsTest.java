package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.CRC32;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.FramesManifest;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.video.VideoSink;

/** What analyze takes as frames: frames folders with and without their marker, image and video sizes. */
class AnalyzeFrameInputsTest {
    private static final Path WORMPOSE = AnalyzeCommandTest.WORMPOSE;

    private static Path wormposeFrames(Path dir, String name, int count) throws IOException {
        Path frames = Files.createDirectories(dir.resolve(name));
        for (int i = 150; i < 150 + count; i++) {
            String f = String.format("%05d.png", i);
            Files.copy(WORMPOSE.resolve(f), frames.resolve(f));
        }
        return frames;
    }

    /** A PNG whose header declares {@code w} × {@code h} grey pixels, with no pixel data behind it. */
    static byte[] declaredPng(int w, int h) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        DataOutputStream out = new DataOutputStream(bytes);
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        ByteArrayOutputStream ihdr = new ByteArrayOutputStream();
        DataOutputStream d = new DataOutputStream(ihdr);
        d.write("IHDR".getBytes(StandardCharsets.US_ASCII));
        d.writeInt(w);
        d.writeInt(h);
        d.write(new byte[] {8, 0, 0, 0, 0});
        out.writeInt(13);
        out.write(ihdr.toByteArray());
        CRC32 crc = new CRC32();
        crc.update(ihdr.toByteArray());
        out.writeInt((int) crc.getValue());
        out.writeInt(0);
        out.write("IEND".getBytes(StandardCharsets.US_ASCII));
        crc.reset();
        crc.update("IEND".getBytes(StandardCharsets.US_ASCII));
        out.writeInt((int) crc.getValue());
        return bytes.toByteArray();
    }

    private static void assertOneLine(CliRun r, String start) {
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().startsWith("wormsim: " + start), r.err());
    }

    @Test
    void framesFolderWithItsMarkerIsAnalysedAtTheMarkersFrameRate(@TempDir Path dir) throws Exception {
        Path frames = wormposeFrames(dir, "frames", 10);
        new FramesManifest(10, 15, 200, 200, "wormsim render test").writeInto(frames);
        CliRun r = CliRun.of("analyze", frames.toString(), "--out", dir.resolve("o").toString());
        assertEquals(0, r.exit(), r.err());
        CentreLineRecording b = CentreLineFile.read(dir.resolve("o/frames.body.txt"));
        assertEquals(10, b.frames().size());
        assertEquals(1 / 15.0, b.frames().get(1).timeS(), 1e-6);
    }

    @Test
    void framesFolderHoldingFewerImagesThanItsMarkerSaysIsRefused(@TempDir Path dir) throws Exception {
        Path frames = wormposeFrames(dir, "frames", 10);
        new FramesManifest(1201, 15, 200, 200, "wormsim render test").writeInto(frames);
        assertOneLine(CliRun.of("analyze", frames.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                frames.resolve("frames.json") + ": says 1201 frames, the folder holds 10 images");
    }

    @Test
    void stagingFolderOfAKilledRenderIsRefused(@TempDir Path dir) throws Exception {
        Path staging = wormposeFrames(dir, ".frames.partial-4242", 5);
        assertOneLine(CliRun.of("analyze", staging.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                staging + ": an unfinished output folder");
    }

    @Test
    void imageDeclaringAHugeSizeIsRefusedBeforeDecoding(@TempDir Path dir) throws Exception {
        Path frames = Files.createDirectory(dir.resolve("huge"));
        Files.write(frames.resolve("0.png"), declaredPng(60000, 60000));
        assertOneLine(CliRun.of("analyze", frames.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                frames.resolve("0.png") + ": 60000x60000 px is too large to analyze (at most 16384 px per side");
    }

    @Test
    void laterImageDeclaringAHugeSizeIsRefusedNamingIt(@TempDir Path dir) throws Exception {
        Path frames = wormposeFrames(dir, "clip", 5);
        Files.write(frames.resolve("00155.png"), declaredPng(20000, 100));
        assertOneLine(CliRun.of("analyze", frames.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                frames.resolve("00155.png") + ": 20000x100 px is too large to analyze");
    }

    @Test
    void folderOfOnePixelImagesIsRefused(@TempDir Path dir) throws Exception {
        Path frames = Files.createDirectory(dir.resolve("dots"));
        for (int i = 0; i < 3; i++) {
            ImageIO.write(new BufferedImage(1, 1, BufferedImage.TYPE_BYTE_GRAY), "png", frames.resolve(i + ".png").toFile());
        }
        assertOneLine(CliRun.of("analyze", frames.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                frames.resolve("0.png") + ": 1x1 px is too small to analyze (at least 16x16)");
    }

    private static Path video(Path file, int w, int h) throws IOException {
        try (VideoSink v = new VideoSink(file, w, h, 5)) {
            for (int k = 0; k < 3; k++) {
                v.write(new byte[w * h]);
            }
        }
        return file;
    }

    @Test
    void videosOutsideTheFrameSizeLimitsAreRefused(@TempDir Path dir) throws Exception {
        Path tiny = video(dir.resolve("tiny.mkv"), 8, 8);
        assertOneLine(CliRun.of("analyze", tiny.toString(), "--out", dir.resolve("o").toString()),
                tiny + ": 8x8 px is too small to analyze");
        Path wide = video(dir.resolve("wide.mkv"), 16400, 16);
        assertOneLine(CliRun.of("analyze", wide.toString(), "--out", dir.resolve("o").toString()),
                wide + ": 16400x16 px is too large to analyze");
    }
}
