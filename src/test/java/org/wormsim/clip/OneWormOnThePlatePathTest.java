package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.io.TrackTable;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;

/**
 * Real clips of one worm, analysed on the default plate path ({@code plate.worms} "all"), give
 * exactly one track, no worm made of specks or debris, and the single-worm path's centre lines
 * ({@code plate.worms} 1): the same status in every frame and the same points, to the files'
 * precision of 0.001 px (a pose fit's last digit may differ), whatever else is in the field.
 */
class OneWormOnThePlatePathTest {
    /** The centre-line files' coordinate precision, px. */
    private static final double PRECISION_PX = 0.0011;

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
            "data/broekmans-omega-turn/Video_S1_omega_turn.avi | input.roi=25,61,691,515",
            "data/tierpsy-lowres/test.avi | stage.mode=auto",
            "data/wormpose-sample/frames | input.fps=15"})
    void aClipOfOneWormIsOneTrackWithTheSingleWormPathsLines(String clip, String set, @TempDir Path dir) {
        CentreLineRecording plate = ClipPipeline.analyze(Path.of(clip), dir.resolve("all"), ClipPipeline.settings(set));
        CentreLineRecording one = ClipPipeline.analyze(Path.of(clip), dir.resolve("one"),
                ClipPipeline.settings(set, "plate.worms=1"));
        Path table = dir.resolve("all").resolve(Path.of(clip).getFileName().toString().replaceFirst("\\.[^.]+$", "")
                + TrackTable.SUFFIX);
        List<TrackTable.Row> rows = TrackTable.read(table);
        assertEquals(1, rows.size(), rows.toString());
        assertTrue(rows.get(0).kept(), rows.toString());
        List<CentreLineFrame> a = plate.frames();
        List<CentreLineFrame> b = one.frames();
        assertEquals(b.size(), a.size());
        for (int i = 0; i < a.size(); i++) {
            assertEquals(b.get(i).status(), a.get(i).status(), "frame " + i);
            if (b.get(i).hasLine()) {
                double[] p = a.get(i).pathPx().toArray();
                double[] q = b.get(i).pathPx().toArray();
                assertEquals(q.length, p.length, "frame " + i);
                for (int k = 0; k < p.length; k++) {
                    assertEquals(q[k], p[k], PRECISION_PX, "frame " + i + ", coordinate " + k);
                }
            }
        }
    }
}
