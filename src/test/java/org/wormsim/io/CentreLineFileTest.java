package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Box;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

class CentreLineFileTest {
    private static CentreLineRecording sample(HeadTag tag, double umPerPx) {
        Map<String, String> prov = new LinkedHashMap<>();
        prov.put("analyzer", "wormsim test");
        prov.put("settings", "{\"a\":1,\"b\":\"x: y\"}");
        List<CentreLineFrame> frames = List.of(
                new CentreLineFrame(0, 0, FrameStatus.OK, Spine.of(new double[] {10, 20, 11, 21, 12, 21})),
                new CentreLineFrame(1, 0.03125, FrameStatus.LOOP, null),
                new CentreLineFrame(2, 0.0625, FrameStatus.OK, Spine.of(new double[] {10.5, 20.25})),
                new CentreLineFrame(3, 0.09375, FrameStatus.DECODE_ERROR, null));
        return new CentreLineRecording("/clips/a b.avi", 640, 480, new Box(5, 6, 300, 200), 32, umPerPx, prov, frames, tag);
    }

    @Test
    void stagePositionsRoundTripAndFilesWithoutThemStillRead(@TempDir Path dir) throws Exception {
        List<CentreLineFrame> frames = List.of(
                new CentreLineFrame(0, 0, FrameStatus.OK, Spine.of(new double[] {10, 20, 11, 21}), 0, 0),
                new CentreLineFrame(1, 0.03125, FrameStatus.LOOP, null, -4.25, 1.5),
                new CentreLineFrame(2, 0.0625, FrameStatus.DECODE_ERROR, null));
        CentreLineRecording r = new CentreLineRecording("/clips/a.avi", 640, 480, new Box(0, 0, 640, 480), 32, Double.NaN,
                Map.of("analyzer", "wormsim test"), frames, null);
        Path f = dir.resolve("s.body.txt");
        CentreLineFile.write(f, r);
        String text = Files.readString(f);
        assertTrue(text.contains("\nframe t status stage path\n"), text);
        assertTrue(text.contains("\n1 0.031250 loop -4.250,1.500\n"), text);
        assertTrue(text.contains("\n2 0.062500 decode_error -\n"), text);
        assertEquals(frames, CentreLineFile.read(f).frames());

        Path old = dir.resolve("old.body.txt");
        CentreLineFile.write(old, sample(null, Double.NaN));
        assertTrue(Files.readString(old).contains("\nframe t status path\n"), "no stage column without stage positions");
        assertTrue(CentreLineFile.read(old).frames().stream().noneMatch(CentreLineFrame::hasStage));
    }

    @Test
    void endWidthsRoundTripBesideStagePositionsAndSwapWhenThePathIsReversed(@TempDir Path dir) throws Exception {
        CentreLineFrame ok = new CentreLineFrame(0, 0, FrameStatus.OK, Spine.of(new double[] {10, 20, 11, 21, 12, 22}), 1, 2, 7.5,
                3.25);
        List<CentreLineFrame> frames = List.of(ok, new CentreLineFrame(1, 0.5, FrameStatus.LOOP, null, 3, 4));
        CentreLineRecording r = new CentreLineRecording("/clips/a.avi", 640, 480, new Box(0, 0, 640, 480), 2, Double.NaN,
                Map.of("analyzer", "wormsim test"), frames, null);
        Path f = dir.resolve("w.body.txt");
        CentreLineFile.write(f, r);
        String text = Files.readString(f);
        assertTrue(text.contains("\nframe t status stage widths path\n"), text);
        assertTrue(text.contains("\n0 0.000000 ok 1.000,2.000 7.50,3.25 10,20 11,21 12,22\n"), text);
        assertTrue(text.contains("\n1 0.500000 loop 3.000,4.000 -\n"), text);
        assertEquals(frames, CentreLineFile.read(f).frames());

        CentreLineFrame back = ok.reversed();
        assertEquals(12, back.pathPx().x(0));
        assertEquals(3.25, back.firstWidthPx());
        assertEquals(7.5, back.lastWidthPx());
        assertEquals(ok, back.reversed());
    }

    @Test
    void writtenCentreLineFileReadsBackIdentically(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("a.body.txt");
        CentreLineRecording r = sample(null, Double.NaN);
        CentreLineFile.write(f, r);
        CentreLineRecording back = CentreLineFile.read(f);
        assertEquals(r.source(), back.source());
        assertEquals(640, back.frameWidthPx());
        assertEquals(480, back.frameHeightPx());
        assertEquals(r.roi(), back.roi());
        assertEquals(32, back.fps());
        assertTrue(Double.isNaN(back.umPerPx()));
        assertEquals(r.provenance(), back.provenance());
        assertEquals(r.frames(), back.frames());
        assertNull(back.headTag());
        assertTrue(Files.readString(f).contains("\n0 0.000000 ok 10,20 11,21 12,21\n1 0.031250 loop\n"));
    }

    @Test
    void headTagAndPixelSizeSurviveARewrite(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("a.body.txt");
        CentreLineFile.write(f, sample(null, 2.5));
        HeadTag tag = new HeadTag(0, 10, 20, HeadTag.Source.MANUAL, 1);
        CentreLineFile.write(f, CentreLineFile.read(f).withHeadTag(tag));
        CentreLineRecording back = CentreLineFile.read(f);
        assertEquals(tag, back.headTag());
        assertEquals(2.5, back.umPerPx());
        assertEquals(4, back.frames().size());
    }

    @Test
    void damagedCentreLineFileIsRejectedNamingFileAndLine(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("a.body.txt");
        CentreLineFile.write(f, sample(null, Double.NaN));
        Files.writeString(f, Files.readString(f).replace("1 0.031250 loop", "1 0.031250 ok"));
        InputException e = assertThrows(InputException.class, () -> CentreLineFile.read(f));
        assertTrue(e.getMessage().startsWith(f + ": line "), e.getMessage());
        Files.writeString(f, "hello\n");
        assertThrows(InputException.class, () -> CentreLineFile.read(f));
        assertTrue(CentreLineFile.readHeader(f).isEmpty());
    }
}
