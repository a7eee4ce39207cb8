package org.wormsim.wcon;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Plates in WCON: the tracker-commons examples of several worms (src/test/resources/wcon/
 * tracker-commons, MIT) read, written back by {@link Wcon#writeWorms} and read again give the
 * same worms with the same times and points; our own plate files keep each worm's frames without
 * a centre line in its own record.
 */
class WconPlateTest {
    private static final Path EXAMPLES = WconReaderTest.FILES.resolve("tracker-commons");

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"count_animals.wcon", "all_movements.wcon"})
    void aTrackerCommonsPlateIsWrittenBackWithTheSameWormsAndData(String name) throws Exception {
        WconReader.Contents in = WconReader.readAll(EXAMPLES.resolve(name));
        assertTrue(in.worms().size() >= 3, name + " holds several worms");
        List<Wcon.WormFrames> worms = new ArrayList<>();
        for (WconReader.Worm w : in.worms()) {
            worms.add(new Wcon.WormFrames(w.id(), w.series().frames(), null,
                    w.series().provenance().get("wcon_record_custom")));
        }
        SkeletonSeries first = in.worms().get(0).series();
        Path out = dir.resolve(name);
        Wcon.writeWorms(out, first.unit(), first.fps(), first.segmentation(), first.provenance(), worms, Wcon.Head.L);
        WconReader.Contents back = WconReader.readAll(out);
        assertEquals(in.worms().stream().map(WconReader.Worm::id).toList(),
                back.worms().stream().map(WconReader.Worm::id).toList());
        for (int k = 0; k < in.worms().size(); k++) {
            List<SkeletonFrame> a = in.worms().get(k).series().frames();
            List<SkeletonFrame> b = back.worms().get(k).series().frames();
            assertEquals(a.size(), b.size(), "worm " + in.worms().get(k).id());
            for (int i = 0; i < a.size(); i++) {
                assertEquals(a.get(i).timeS(), b.get(i).timeS(), 0, "time");
                assertEquals(a.get(i).hasLine(), b.get(i).hasLine());
                if (a.get(i).hasLine()) {
                    assertArrayEquals(a.get(i).spine().toArray(), b.get(i).spine().toArray(), 0, "points");
                }
            }
        }
    }

    @Test
    void eachWormOfOurPlateKeepsItsOwnFramesWithoutALine() throws Exception {
        Spine line = Spine.of(new double[] {0, 0, 10, 0, 20, 0});
        List<SkeletonFrame> one = List.of(new SkeletonFrame(0, 0, FrameStatus.OK, line),
                new SkeletonFrame(1, 0.5, FrameStatus.TOUCHING, null), new SkeletonFrame(2, 1.0, FrameStatus.OK, line));
        List<SkeletonFrame> two = List.of(new SkeletonFrame(0, 0, FrameStatus.NO_WORM, null),
                new SkeletonFrame(1, 0.5, FrameStatus.OK, line.translated(5, 5)),
                new SkeletonFrame(2, 1.0, FrameStatus.TOUCHING, null));
        Path out = dir.resolve("plate.wcon");
        Wcon.writeWorms(out, LengthUnit.PX, 2, "pixel_path", Map.of("analyzer", "test"),
                List.of(new Wcon.WormFrames("1", one, null), new Wcon.WormFrames("4", two, null)), Wcon.Head.L);
        WconReader.Contents back = WconReader.readAll(out);
        assertEquals(List.of("1", "4"), back.worms().stream().map(WconReader.Worm::id).toList());
        List<SkeletonFrame> b1 = back.worms().get(0).series().frames();
        List<SkeletonFrame> b2 = back.worms().get(1).series().frames();
        assertEquals(List.of(FrameStatus.OK, FrameStatus.TOUCHING, FrameStatus.OK), b1.stream().map(SkeletonFrame::status).toList());
        assertEquals(List.of(FrameStatus.NO_WORM, FrameStatus.OK, FrameStatus.TOUCHING),
                b2.stream().map(SkeletonFrame::status).toList());
        assertNull(b2.get(0).spine());
        assertEquals(25, b2.get(1).spine().x(2), 0);
        assertEquals(5, b2.get(1).spine().y(2), 0);
        assertEquals(2, back.worms().get(1).series().fps(), 0, "the file's frame rate reaches every worm");
    }

    @Test
    void twoWormsOfOneIdAreRefused() {
        List<SkeletonFrame> f = List.of(new SkeletonFrame(0, 0, FrameStatus.NO_WORM, null));
        assertThrows(IllegalArgumentException.class, () -> Wcon.writeWorms(dir.resolve("x.wcon"), LengthUnit.PX, 1, "p",
                Map.of(), List.of(new Wcon.WormFrames("1", f, null), new Wcon.WormFrames("1", f, null)), Wcon.Head.UNKNOWN));
    }
}
