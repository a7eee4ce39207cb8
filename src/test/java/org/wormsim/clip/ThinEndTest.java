package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.BasicStroke;
import java.awt.geom.Line2D;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * A track in the agar touching the worm's end (a dark line 3 px wide, 30 px long, at 45° from the
 * body's end) makes the skeleton's longest path run out along it: a clean path, but its end is
 * not the worm's. Its half-width there is a quarter of the worm's (12 px wide, drawn with Java2D
 * on a light field), below {@code coils.minEndWidthOfBody} (0.5) of it, so the frame's pose is
 * fitted instead, and the fitted line ends on the body.
 */
class ThinEndTest {
    private static final int W = 360;
    private static final int H = 200;
    private static final double Y = 80;
    private static final double SPUR_PX = 30;

    private static double left(int i) {
        return 60 + i;
    }

    private static double right(int i) {
        return left(i) + 200;
    }

    private static boolean spur(int i) {
        return i >= 15 && i < 25;
    }

    private static Path frames(Path dir, int count) throws Exception {
        return DrawnFrames.write(dir, count, W, H, (i, g) -> {
            g.draw(new Line2D.Double(left(i), Y, right(i), Y));
            if (spur(i)) {
                g.setStroke(new BasicStroke(3, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND));
                double d = SPUR_PX / Math.sqrt(2);
                g.draw(new Line2D.Double(right(i) + 2, Y + 2, right(i) + 2 + d, Y + 2 + d));
            }
        });
    }

    @Test
    void aPathRunningOutAlongATrackIsFittedAndTheFitEndsOnTheBody(@TempDir Path dir) throws Exception {
        CentreLineRecording rec = ClipPipeline.analyze(frames(dir, 30), dir.resolve("out"), ClipPipeline.settings("input.fps=10"));
        List<CentreLineFrame> f = rec.frames();
        assertEquals(30, f.size());
        for (int i = 0; i < 30; i++) {
            CentreLineFrame c = f.get(i);
            if (!spur(i)) {
                assertEquals(FrameStatus.OK, c.status(), "frame " + i);
                continue;
            }
            assertEquals(FrameStatus.REFITTED, c.status(), "frame " + i + ", the track at its end");
            Spine p = c.pathPx();
            double ends = Math.max(p.x(0), p.x(p.size() - 1));
            double endY = p.x(0) > p.x(p.size() - 1) ? p.y(0) : p.y(p.size() - 1);
            double tipX = right(i) + 6;
            System.out.printf("frame %d: end (%.1f, %.1f), %.1f px from the body's tip%n", i, ends, endY, Math.hypot(ends - tipX, endY - Y));
            assertTrue(Math.hypot(ends - tipX, endY - Y) <= 6, "frame " + i + ": the line ends at (" + ends
                    + ", " + endY + "), more than the body's half-width from its tip (" + tipX + ", " + Y + ")");
        }
    }
}
