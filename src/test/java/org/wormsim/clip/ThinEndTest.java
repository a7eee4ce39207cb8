package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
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
        Path folder = Files.createDirectories(dir.resolve("frames"));
        for (int i = 0; i < count; i++) {
            BufferedImage img = new BufferedImage(W, H, BufferedImage.TYPE_BYTE_GRAY);
            Graphics2D g = img.createGraphics();
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(new Color(200, 200, 200));
            g.fillRect(0, 0, W, H);
            g.setColor(new Color(60, 60, 60));
            g.setStroke(new BasicStroke(12, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(new Line2D.Double(left(i), Y, right(i), Y));
            if (spur(i)) {
                g.setStroke(new BasicStroke(3, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND));
                double d = SPUR_PX / Math.sqrt(2);
                g.draw(new Line2D.Double(right(i) + 2, Y + 2, right(i) + 2 + d, Y + 2 + d));
            }
            g.dispose();
            for (int k = 0; k < W * H; k += 7) {
                int v = img.getRaster().getSample(k % W, k / W, 0);
                img.getRaster().setSample(k % W, k / W, 0, v + ((k / 7) % 5) - 2);
            }
            ImageIO.write(img, "png", folder.resolve(String.format("%03d.png", i)).toFile());
        }
        return folder;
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
