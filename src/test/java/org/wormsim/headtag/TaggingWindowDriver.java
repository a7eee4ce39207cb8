package org.wormsim.headtag;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.wormsim.skeleton.Spine;

/**
 * Runs the tagging window on a display (Xvfb in {@link TaggingWindowTest}) and drives it with
 * synthetic mouse and key events: click end 2 of the first clip, skip the second, press 1 on the
 * third, undo that, go back one clip, then save a screenshot. Exit code 0 when all went through.
 */
public final class TaggingWindowDriver {
    private TaggingWindowDriver() {
    }

    public static void main(String[] args) throws Exception {
        Path folder = Path.of(args[0]);
        Path shot = Path.of(args[1]);
        TaggingSession session = TaggingSession.open(folder);
        AtomicReference<TaggingWindow> win = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            TaggingWindow w = new TaggingWindow(session, TaggingWindowDriver::plate);
            w.setLocation(0, 0);
            w.setVisible(true);
            win.set(w);
        });
        Robot robot = new Robot();
        robot.setAutoDelay(60);
        robot.waitForIdle();
        Thread.sleep(500);
        Spine p = session.current().shown().pathPx();
        Point end2 = onEdt(() -> win.get().screenPointOf(p.x(p.size() - 1) + 0.5, p.y(p.size() - 1) + 0.5));
        robot.mouseMove(end2.x, end2.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        for (int key : new int[] {KeyEvent.VK_S, KeyEvent.VK_1, KeyEvent.VK_U, KeyEvent.VK_LEFT}) {
            robot.keyPress(key);
            robot.keyRelease(key);
            robot.waitForIdle();
        }
        Thread.sleep(300);
        Rectangle bounds = onEdt(() -> win.get().getBounds());
        ImageIO.write(robot.createScreenCapture(bounds), "png", shot.toFile());
        String status = onEdt(() -> win.get().statusText());
        System.out.println(status);
        SwingUtilities.invokeAndWait(() -> win.get().dispose());
        System.exit(status.startsWith("1 of 3 clips tagged, 1 skipped — clip 2 of 3") ? 0 : 3);
    }

    private static <T> T onEdt(java.util.function.Supplier<T> s) throws Exception {
        AtomicReference<T> r = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> r.set(s.get()));
        return r.get();
    }

    /** A stand-in video frame: agar-gray with a dark worm along each clip's centre line. */
    private static BufferedImage plate(TaggingSession.Clip c) {
        org.wormsim.base.Box roi = c.recording().roi();
        BufferedImage img = new BufferedImage(roi.right(), roi.bottom(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(new Color(200, 200, 190));
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        g.setColor(new Color(40, 40, 40));
        g.setStroke(new java.awt.BasicStroke(10, java.awt.BasicStroke.CAP_ROUND, java.awt.BasicStroke.JOIN_ROUND));
        Spine p = c.shown().pathPx();
        for (int i = 1; i < p.size(); i++) {
            g.drawLine((int) p.x(i - 1), (int) p.y(i - 1), (int) p.x(i), (int) p.y(i));
        }
        g.dispose();
        return img;
    }
}
