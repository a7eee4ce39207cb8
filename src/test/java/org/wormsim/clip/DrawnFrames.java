package org.wormsim.clip;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * A folder of PNG frames drawn with Java2D for the analyzer's tests: a light field (gray 200), a
 * dark pen (gray 60) 12 px wide with round ends, antialiased, and a faint fixed pattern of ±2 gray
 * levels on every seventh pixel, so the local threshold sees noise.
 */
final class DrawnFrames {
    /** Draws frame {@code i} with {@code g}, its pen set as above. */
    @FunctionalInterface
    interface Painter {
        void paint(int i, Graphics2D g);
    }

    private DrawnFrames() {
    }

    /** {@code count} frames of {@code w × h} in {@code dir/frames}, named 000.png …; the folder. */
    static Path write(Path dir, int count, int w, int h, Painter painter) throws Exception {
        Path folder = Files.createDirectories(dir.resolve("frames"));
        for (int i = 0; i < count; i++) {
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_BYTE_GRAY);
            Graphics2D g = img.createGraphics();
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(new Color(200, 200, 200));
            g.fillRect(0, 0, w, h);
            g.setColor(new Color(60, 60, 60));
            g.setStroke(new BasicStroke(12, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            painter.paint(i, g);
            g.dispose();
            for (int k = 0; k < w * h; k += 7) {
                int v = img.getRaster().getSample(k % w, k / w, 0);
                img.getRaster().setSample(k % w, k / w, 0, v + ((k / 7) % 5) - 2);
            }
            ImageIO.write(img, "png", folder.resolve(String.format("%03d.png", i)).toFile());
        }
        return folder;
    }
}
