package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import java.util.stream.Stream;
import org.wormsim.clip.ProgressLine;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.video.TestVideos;
import picocli.CommandLine;

class AnalyzeCommandTest {
    static final Path TIERPSY = Path.of("data/tierpsy-lowres/test.avi");
    static final Path BROEKMANS = Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi");
    static final Path WORMPOSE = Path.of("data/wormpose-sample/frames");

    record Run(int exit, String out, String err) {
    }

    static Run run(String... args) {
        CommandLine cl = WormsimCommand.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        int exit = cl.execute(args);
        return new Run(exit, out.toString(), err.toString());
    }

    private static List<String> listing(Path dir) throws Exception {
        if (!Files.exists(dir)) {
            return List.of();
        }
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void videoBecomesCentreLineFileWconAndOverlay(@TempDir Path out) throws Exception {
        Run r = run("analyze", TIERPSY.toString(), "--frames", "0:59", "--overlay", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("60 frames: ok"), r.out());
        assertEquals(List.of("test.body.txt", "test.overlay.avi", "test.tracks.csv", "test.wcon"), listing(out), "no temporary files left");
        CentreLineRecording b = CentreLineFile.read(out.resolve("test.body.txt"));
        assertEquals(60, b.frames().size());
        assertEquals(15, b.fps());
        assertEquals(128, b.frameWidthPx());
        assertTrue(Double.isNaN(b.umPerPx()));
        assertTrue(b.provenance().get("settings").contains("\"frames\":\"0:59\""));
        assertTrue(b.provenance().get("analyzer").startsWith("wormsim "));
        assertTrue(Files.readString(out.resolve("test.body.txt")).contains("# um_per_px: unknown\n# unit: px\n"));
        JsonNode w = Json.mapper().readTree(out.resolve("test.wcon").toFile());
        assertEquals("pixels", w.at("/units/x").asText());
        assertEquals("?", w.at("/data/0/head").asText());
        long ok = b.frames().stream().filter(f -> f.ok()).count();
        assertEquals(ok, w.at("/data/0/t").size());
        assertEquals(b.frames().stream().filter(f -> f.ok()).findFirst().get().pathPx().size(), w.at("/data/0/x/0").size());
        assertTrue(Files.size(out.resolve("test.overlay.avi")) > 10_000);
    }

    @Test
    void matroskaAndMp4InputsAreAnalysedToo(@TempDir Path dir) throws Exception {
        Path mkv = TestVideos.transcode(TIERPSY, dir.resolve("clip_a.mkv"), "matroska",
                org.bytedeco.ffmpeg.global.avcodec.AV_CODEC_ID_FFV1, 30);
        Path mp4 = TestVideos.transcode(TIERPSY, dir.resolve("clip_b.mp4"), "mp4",
                org.bytedeco.ffmpeg.global.avcodec.AV_CODEC_ID_MPEG4, 30);
        Path out = dir.resolve("o");
        Run r = run("analyze", mkv.toString(), mp4.toString(), "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        for (String name : List.of("clip_a", "clip_b")) {
            CentreLineRecording b = CentreLineFile.read(out.resolve(name + ".body.txt"));
            assertEquals(30, b.frames().size(), name);
            assertTrue(b.frames().stream().filter(f -> f.ok()).count() >= 25, name + ": " + r.out());
        }
    }

    @Test
    void imageFolderWithPixelSizeGivesMicrometreWconAndPngOverlay(@TempDir Path out) throws Exception {
        Run r = run("analyze", WORMPOSE.toString(), "--fps", "15", "--frames", "150:159", "--um-per-px", "4",
                "--overlay", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        CentreLineRecording b = CentreLineFile.read(out.resolve("frames.body.txt"));
        assertEquals(10, b.frames().size());
        assertEquals(150, b.frames().get(0).index());
        assertEquals(10.0, b.frames().get(0).timeS(), 1e-9);
        assertEquals(4.0, b.umPerPx());
        JsonNode w = Json.mapper().readTree(out.resolve("frames.wcon").toFile());
        assertEquals("um", w.at("/units/x").asText());
        assertEquals(10, listing(out.resolve("frames.overlay")).size());
    }

    @Test
    void upToDateClipIsSkippedUnlessForcedOrSettingsChange(@TempDir Path out) throws Exception {
        String[] args = {"analyze", TIERPSY.toString(), "--frames", "0:9", "--out", out.toString()};
        assertEquals(0, run(args).exit());
        Path body = out.resolve("test.body.txt");
        FileTime first = Files.getLastModifiedTime(body);
        Run again = run(args);
        assertEquals(0, again.exit());
        assertTrue(again.out().contains("up to date, skipped"), again.out());
        assertEquals(first, Files.getLastModifiedTime(body));
        Run forced = run("analyze", TIERPSY.toString(), "--frames", "0:9", "--force", "--out", out.toString());
        assertTrue(forced.out().contains("10 frames"), forced.out());
        Run changed = run("analyze", TIERPSY.toString(), "--frames", "0:9", "--set", "region.minAreaPx=40",
                "--out", out.toString());
        assertTrue(changed.out().contains("10 frames"), "new settings redo the clip: " + changed.out());
    }

    @Test
    void upToDateFollowsTheInputsContentNotItsModificationTime(@TempDir Path dir) throws Exception {
        Path clip = dir.resolve("clip.avi");
        Files.copy(TIERPSY, clip);
        Path out = dir.resolve("out");
        String[] args = {"analyze", clip.toString(), "--frames", "0:4", "--out", out.toString()};
        assertEquals(0, run(args).exit());
        Path body = out.resolve("clip.body.txt");
        assertTrue(CentreLineFile.readHeader(body).get("input_content").matches(Files.size(clip)
                + " bytes, sha256 [0-9a-f]{64}"), Files.readString(body).substring(0, 600));

        Files.setLastModifiedTime(clip, FileTime.fromMillis(System.currentTimeMillis() + 60_000));
        Run touched = run(args);
        assertTrue(touched.out().contains("up to date, skipped"), "same content touched newer: " + touched.out());

        Path other = TestVideos.transcode(TIERPSY, dir.resolve("other.avi"), "avi",
                org.bytedeco.ffmpeg.global.avcodec.AV_CODEC_ID_MPEG4, 10);
        Files.copy(other, clip, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.setLastModifiedTime(clip, FileTime.fromMillis(Files.getLastModifiedTime(body).toMillis() - 3_600_000));
        Run replaced = run(args);
        assertEquals(0, replaced.exit(), replaced.err());
        assertTrue(replaced.out().contains("5 frames"), "replaced by other content with an older time: " + replaced.out());
    }

    @Test
    void anImageFolderIsUpToDateWhileItsFilesAreTheSame(@TempDir Path dir) throws Exception {
        Path frames = Files.createDirectories(dir.resolve("frames"));
        for (int i = 0; i < 4; i++) {
            Files.copy(WORMPOSE.resolve(String.format("%05d.png", i)), frames.resolve(String.format("%05d.png", i)));
        }
        Path out = dir.resolve("out");
        String[] args = {"analyze", frames.toString(), "--fps", "10", "--out", out.toString()};
        assertEquals(0, run(args).exit());
        assertTrue(run(args).out().contains("up to date, skipped"));
        FileTime t = Files.getLastModifiedTime(frames.resolve("00002.png"));
        Files.copy(WORMPOSE.resolve("00100.png"), frames.resolve("00002.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.setLastModifiedTime(frames.resolve("00002.png"), FileTime.fromMillis(t.toMillis() - 3_600_000));
        Files.setLastModifiedTime(frames, FileTime.fromMillis(t.toMillis() - 3_600_000));
        Run replaced = run(args);
        assertTrue(replaced.out().contains("4 frames"), "one frame replaced by an older file: " + replaced.out());
    }

    @Test
    void aSecondAnalysisOfTheSameClipIntoTheSameFolderIsRefusedAndLeavesTheFirstsFilesAlone(@TempDir Path dir)
            throws Exception {
        Path out = dir.resolve("out");
        java.util.concurrent.CompletableFuture<Run> first = java.util.concurrent.CompletableFuture.supplyAsync(
                () -> run("analyze", TIERPSY.toString(), "--overlay", "--out", out.toString()));
        Path lock = out.resolve(".test.lock");
        long until = System.nanoTime() + 60_000_000_000L;
        while (!Files.exists(lock) && !first.isDone() && System.nanoTime() < until) {
            Thread.sleep(1);
        }
        assertTrue(Files.exists(lock), "the first analysis holds its clip's lock");

        Run second = run("analyze", TIERPSY.toString(), "--force", "--out", out.toString());

        assertBadInput(second, "outputs of " + out.resolve("test") + ": being written by process "
                + ProcessHandle.current().pid());
        Run done = first.get(120, java.util.concurrent.TimeUnit.SECONDS);
        assertEquals(0, done.exit(), done.err());
        assertEquals(List.of("test.body.txt", "test.overlay.avi", "test.tracks.csv", "test.wcon"), listing(out), "no lock or temporary file left");
    }

    @Test
    void rerunAfterAnInterruptedRunCleansUpAndFinishes(@TempDir Path out) throws Exception {
        Files.writeString(out.resolve(".test.body.txt.123.part"), "half a file");
        Files.createDirectories(out.resolve(".test.overlay.avi.9.part.avi"));
        Run r = run("analyze", TIERPSY.toString(), "--frames", "0:4", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertEquals(List.of("test.body.txt", "test.tracks.csv", "test.wcon"), listing(out));
    }

    @Test
    void batchGoesOnAfterAFailedClipAndExitsOne(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("out");
        Path missing = dir.resolve("missing.avi");
        Run r = run("analyze", missing.toString(), TIERPSY.toString(), "--frames", "0:19", "--out", out.toString());
        assertEquals(1, r.exit());
        assertTrue(r.err().contains("wormsim: " + missing + ": no such file or folder"), r.err());
        assertTrue(r.out().contains("1 of 2 clips done, 1 failed"), r.out());
        assertTrue(r.out().contains("FAILED " + missing), r.out());
        assertTrue(r.out().contains("20 frames: ok"), "per-clip counts by status: " + r.out());
        assertEquals(List.of("test.body.txt", "test.tracks.csv", "test.wcon"), listing(out));
    }

    @Test
    void missingFileExitsTwoNamingIt(@TempDir Path dir) {
        Path f = dir.resolve("nope.avi");
        assertBadInput(run("analyze", f.toString(), "--out", dir.resolve("o").toString()), f + ": no such file or folder");
    }

    @Test
    void truncatedVideoIsRejectedWithoutAPartialCentreLineFile(@TempDir Path dir) throws Exception {
        Path cut = dir.resolve("cut.avi");
        byte[] all = Files.readAllBytes(BROEKMANS);
        Files.write(cut, java.util.Arrays.copyOf(all, all.length * 2 / 5));
        Path out = dir.resolve("o");
        Run r = run("analyze", cut.toString(), "--roi", "25,61,691,515", "--overlay", "--out", out.toString());
        assertBadInput(r, cut + ": truncated or corrupt video");
        assertEquals(List.of(), listing(out), "nothing written, nothing left over");
    }

    @Test
    void videoDamagedInTheMiddleIsRejectedRatherThanMisnumbered(@TempDir Path dir) throws Exception {
        byte[] all = Files.readAllBytes(TIERPSY);
        java.util.Random rnd = new java.util.Random(1);
        for (int i = 200_000; i < 260_000; i++) {
            all[i] = (byte) rnd.nextInt(256);
        }
        Path bad = Files.write(dir.resolve("garbled.avi"), all);
        Path out = dir.resolve("o");
        assertBadInput(run("analyze", bad.toString(), "--out", out.toString()), bad + ": truncated or corrupt video");
        assertEquals(List.of(), listing(out));
    }

    @Test
    void videoWithZeroFramesExitsTwo(@TempDir Path dir) throws Exception {
        Path f = TestVideos.zeroFrames(dir.resolve("empty.avi"));
        Run r = run("analyze", f.toString(), "--out", dir.resolve("o").toString());
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().startsWith("wormsim: " + f + ": "), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertFalse(Files.exists(dir.resolve("o/empty.body.txt")));
    }

    @Test
    void frameRangeBeyondTheEndExitsTwo(@TempDir Path dir) {
        assertBadInput(run("analyze", TIERPSY.toString(), "--frames", "9000:", "--out", dir.toString()),
                TIERPSY + ": no frames at or after frame 9000");
    }

    @Test
    void textFileNamedAviExitsTwo(@TempDir Path dir) throws Exception {
        Path f = Files.writeString(dir.resolve("notes.avi"), "this is not a video\n");
        assertBadInput(run("analyze", f.toString(), "--out", dir.resolve("o").toString()),
                f + ": not a video FFmpeg can read (Invalid data found when processing input)");
    }

    @Test
    void roiOutsideTheFrameExitsTwo(@TempDir Path dir) {
        assertBadInput(run("analyze", TIERPSY.toString(), "--roi", "100,50,64,64", "--out", dir.toString()),
                TIERPSY + ": ROI 100,50,64,64 (x,y,w,h) is outside the 128x96 frame");
    }

    @Test
    void malformedRoiExitsTwo(@TempDir Path dir) {
        assertBadInput(run("analyze", TIERPSY.toString(), "--roi", "1,2,3", "--out", dir.toString()),
                "--roi: expected x,y,w,h, got '1,2,3'");
    }

    @Test
    void emptyImageFolderExitsTwo(@TempDir Path dir) throws Exception {
        Path empty = Files.createDirectory(dir.resolve("frames"));
        Files.writeString(empty.resolve("readme.txt"), "no images here");
        assertBadInput(run("analyze", empty.toString(), "--fps", "10", "--out", dir.resolve("o").toString()),
                empty + ": folder holds no PNG, JPEG or TIFF images");
    }

    @Test
    void folderOfVideosSaysToPassTheVideos(@TempDir Path dir) throws Exception {
        Path clips = Files.createDirectory(dir.resolve("clips"));
        Files.copy(TIERPSY, clips.resolve("a.avi"));
        assertBadInput(run("analyze", clips.toString(), "--fps", "15", "--out", dir.resolve("o").toString()),
                clips + ": folder holds no PNG, JPEG or TIFF images (it holds videos: pass them as inputs");
    }

    @Test
    void inputsWhoseOutputsWouldCollideExitTwo(@TempDir Path dir) throws Exception {
        Path a = Files.createDirectories(dir.resolve("a"));
        Path b = Files.createDirectories(dir.resolve("b"));
        Files.copy(TIERPSY, a.resolve("clip.avi"));
        Files.copy(TIERPSY, b.resolve("clip.avi"));
        assertBadInput(run("analyze", a.resolve("clip.avi").toString(), b.resolve("clip.avi").toString(), "--out",
                dir.resolve("o").toString()), b.resolve("clip.avi") + ": its outputs would overwrite those of "
                + a.resolve("clip.avi"));
    }

    @Test
    void imageFolderWithoutFrameRateExitsTwo(@TempDir Path dir) {
        assertBadInput(run("analyze", WORMPOSE.toString(), "--out", dir.toString()),
                WORMPOSE + ": an image folder has no frame rate; pass --fps");
    }

    @Test
    void unreadableImageInAFolderIsADecodeErrorFrame(@TempDir Path dir) throws Exception {
        Path frames = Files.createDirectory(dir.resolve("clip"));
        for (int i = 150; i < 155; i++) {
            Files.copy(WORMPOSE.resolve(String.format("%05d.png", i)), frames.resolve(String.format("%05d.png", i)));
        }
        Files.writeString(frames.resolve("00152.png"), "broken");
        Run r = run("analyze", frames.toString(), "--fps", "15", "--out", dir.resolve("o").toString());
        assertEquals(0, r.exit(), r.err());
        CentreLineRecording b = CentreLineFile.read(dir.resolve("o/clip.body.txt"));
        assertEquals(5, b.frames().size());
        assertEquals(FrameStatus.DECODE_ERROR, b.frames().get(2).status());
    }

    @Test
    void outputFolderThatIsAFileExitsTwo(@TempDir Path dir) throws Exception {
        Path f = Files.writeString(dir.resolve("out"), "x");
        assertBadInput(run("analyze", TIERPSY.toString(), "--out", f.toString()), f + ": --out must be a folder");
    }

    @Test
    void progressBarShowsFramesRateAndTimeLeft() {
        StringWriter w = new StringWriter();
        ProgressLine p = new ProgressLine(new PrintWriter(w), true);
        p.start("clip", 100);
        for (int i = 0; i < 10; i++) {
            p.advance();
        }
        assertTrue(w.toString().matches("(?s)\\rclip \\[#* *\\] 1/100 frames +[0-9]+ frames/s.*left.*"), w.toString());
        p.finish();
        assertTrue(w.toString().contains("10/100 frames"), w.toString());
        StringWriter quiet = new StringWriter();
        ProgressLine q = new ProgressLine(new PrintWriter(quiet), false);
        q.start("clip", 100);
        q.advance();
        q.finish();
        assertEquals("", quiet.toString(), "silent when not a terminal");
    }

    @Test
    void badConfigValueExitsTwoNamingTheKey(@TempDir Path dir) {
        assertBadInput(run("analyze", TIERPSY.toString(), "--set", "thinning.algorithm=\"magic\"", "--out", dir.toString()),
                "thinning.algorithm: must be one of guo_hall, zhang_suen (in any case), got 'magic'");
    }

    @Test
    void benchAnalyzeReportsDecodeAndPipelineSpeed() {
        Run r = run("bench", "analyze", TIERPSY.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().matches("(?s).*decode only: +563 frames in [0-9.]+ s = [0-9]+ frames/s.*"), r.out());
        assertTrue(r.out().matches("(?s).*whole pipeline, cold: 563 frames in [0-9.]+ s = [0-9]+ frames/s.*"), r.out());
        assertTrue(r.out().matches("(?s).*whole pipeline, warm: 563 frames in [0-9.]+ s = [0-9]+ frames/s .*% of decode-only.*"),
                r.out());
        assertTrue(r.out().matches("(?s).*warm-up: [0-9]+ passes of decode-only and pipeline.*"), r.out());
    }

    private static void assertBadInput(Run r, String message) {
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().startsWith("wormsim: " + message), r.err());
        assertEquals(1, r.err().strip().lines().count(), "one line: " + r.err());
    }
}
