package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import java.util.function.IntFunction;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;

/**
 * Odd coil input gets a clear status for every frame and no exception: a worm that never uncoils
 * (a closed ring in every frame), a clip that starts coiled, and frames in which the worm falls
 * apart into two blobs in the middle of a coil. Drawn with Java2D: a dark body 12 px wide on a
 * light field, the ring enclosing agar.
 */
class OddCoilInputTest {
    private static final int W = 320;
    private static final int H = 240;

    private enum Shape { RING, BAR, TWO_BLOBS }

    private static Path frames(Path dir, int count, IntFunction<Shape> shape) throws Exception {
        return DrawnFrames.write(dir, count, W, H, (i, g) -> {
            double x = 60 + i;
            switch (shape.apply(i)) {
                case RING -> g.draw(new Ellipse2D.Double(x + 40, 60, 64, 64));
                case BAR -> g.draw(new Line2D.Double(x, 120, x + 200, 120));
                case TWO_BLOBS -> {
                    g.draw(new Line2D.Double(x, 120, x + 60, 120));
                    g.draw(new Line2D.Double(x + 130, 120, x + 200, 120));
                }
            }
        });
    }

    private static CentreLineRecording analyze(Path dir, Path folder) {
        return ClipPipeline.analyze(folder, dir.resolve("out"), ClipPipeline.settings("input.fps=10"));
    }

    @Test
    void aWormThatNeverUncoilsKeepsItsLoopVerdicts(@TempDir Path dir) throws Exception {
        CentreLineRecording rec = analyze(dir, frames(dir, 20, i -> Shape.RING));
        assertEquals(20, rec.frames().size());
        for (CentreLineFrame f : rec.frames()) {
            assertEquals(FrameStatus.LOOP, f.status(), "frame " + f.index() + ": no clean frame gives the worm's body");
        }
    }

    @Test
    void aClipThatStartsCoiledIsFittedBackwardFromItsFirstCleanFrame(@TempDir Path dir) throws Exception {
        CentreLineRecording rec = analyze(dir, frames(dir, 30, i -> i < 10 ? Shape.RING : Shape.BAR));
        List<CentreLineFrame> f = rec.frames();
        for (int i = 0; i < 30; i++) {
            Set<FrameStatus> expected = i < 10 ? EnumSet.of(FrameStatus.COILED, FrameStatus.UNRESOLVED) : EnumSet.of(FrameStatus.OK);
            assertTrue(expected.contains(f.get(i).status()), "frame " + i + ": " + f.get(i).status());
        }
    }

    /**
     * The largest blob holds a third of the worm: the whole body drawn into it (folded on itself)
     * would explain its pixels, but no worm hides two thirds of its area by lying on itself, so
     * the frames are unresolved ({@code coils.minAreaOfBody}).
     */
    @Test
    void aWormFallenApartInTheMiddleOfACoilIsUnresolved(@TempDir Path dir) throws Exception {
        // one worm by the single-worm path: on a plate, a piece 70 px from the rest would be a worm of its own (docs/ANALYZER.md, "Plates")
        CentreLineRecording rec = ClipPipeline.analyze(frames(dir, 40,
                i -> i < 10 || i >= 30 ? Shape.BAR : i < 15 || i >= 25 ? Shape.RING : Shape.TWO_BLOBS), dir.resolve("out"),
                ClipPipeline.settings("input.fps=10", "plate.worms=1"));
        List<CentreLineFrame> f = rec.frames();
        for (int i = 0; i < 40; i++) {
            FrameStatus s = f.get(i).status();
            if (i < 10 || i >= 30) {
                assertEquals(FrameStatus.OK, s, "frame " + i);
            } else if (i >= 15 && i < 25) {
                assertEquals(FrameStatus.UNRESOLVED, s, "frame " + i + ", in two blobs");
            } else {
                assertTrue(s.fitted(), "frame " + i + ": " + s);
            }
        }
    }
}
