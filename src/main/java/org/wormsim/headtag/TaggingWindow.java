package org.wormsim.headtag;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.RenderingHints;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.HashMap;
import java.util.Map;
import java.util.function.Function;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import org.wormsim.base.Box;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

/**
 * The head-tagging window: a view of a {@link TaggingSession}. It shows the clip's first frame
 * with a centre line (the region analysed), the line in yellow, its ends marked 1 (green) and 2
 * (cyan), and the head once tagged (red ring). Click the head end, or press 1 or 2 for a marked
 * end; ← and → move between clips, S skips, U (or Ctrl+Z) undoes, Q or Esc closes. The status
 * line says how many clips are tagged. All state changes go through the session.
 */
public final class TaggingWindow extends JFrame {
    private static final long serialVersionUID = 1L;
    static final String HELP = "Click the head end, or press 1 / 2 for a marked end.   ←/→ clip   S skip   U undo   Q quit";

    private final transient TaggingSession session;
    private final transient Function<TaggingSession.Clip, BufferedImage> images;
    private final transient Map<String, BufferedImage> cache = new HashMap<>();
    private final Canvas canvas = new Canvas();
    private final JLabel status = new JLabel();
    private String message = "";

    /**
     * @param images the frame a clip shows, full-frame pixels (null when it cannot be read: the
     *     centre line is drawn on gray)
     */
    public TaggingWindow(TaggingSession session, Function<TaggingSession.Clip, BufferedImage> images) {
        super("wormsim tag");
        this.session = session;
        this.images = images;
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        JLabel help = new JLabel(HELP);
        help.setBorder(javax.swing.BorderFactory.createEmptyBorder(4, 8, 4, 8));
        status.setBorder(javax.swing.BorderFactory.createEmptyBorder(4, 8, 4, 8));
        status.setFont(status.getFont().deriveFont(Font.BOLD));
        add(help, BorderLayout.NORTH);
        add(canvas, BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        canvas.setPreferredSize(new java.awt.Dimension(900, 600));
        canvas.setFocusable(true);
        canvas.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                double[] p = canvas.toImage(e.getX(), e.getY());
                act(() -> session.clickAt(p[0], p[1]), "tagged");
            }
        });
        canvas.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                key(e);
            }
        });
        pack();
        refresh();
    }

    /** Where image pixel (x, y) of the shown clip appears on the screen (for tests and drivers). */
    public Point screenPointOf(double x, double y) {
        int[] c = canvas.toCanvas(x, y);
        Point p = new Point(c[0], c[1]);
        SwingUtilities.convertPointToScreen(p, canvas);
        return p;
    }

    /** The status line's text. */
    public String statusText() {
        return status.getText();
    }

    private void key(KeyEvent e) {
        boolean ctrlZ = e.getKeyCode() == KeyEvent.VK_Z && e.isControlDown();
        switch (e.getKeyCode()) {
            case KeyEvent.VK_LEFT -> act(session::previous, "");
            case KeyEvent.VK_RIGHT -> act(session::next, "");
            case KeyEvent.VK_1, KeyEvent.VK_NUMPAD1 -> act(() -> session.chooseEnd(0), "tagged end 1");
            case KeyEvent.VK_2, KeyEvent.VK_NUMPAD2 -> act(() -> session.chooseEnd(1), "tagged end 2");
            case KeyEvent.VK_S -> act(session::skip, "skipped");
            case KeyEvent.VK_U -> act(() -> message(session.undo() ? "undone" : "nothing to undo"), null);
            case KeyEvent.VK_Q, KeyEvent.VK_ESCAPE -> dispose();
            default -> {
                if (ctrlZ) {
                    act(() -> message(session.undo() ? "undone" : "nothing to undo"), null);
                }
            }
        }
    }

    /** An action that may fail with a user-facing message. */
    private interface Action {
        void run() throws IOException;
    }

    private void act(Action a, String done) {
        try {
            a.run();
            if (done != null) {
                message = done;
            }
        } catch (IllegalArgumentException e) {
            message = e.getMessage();
        } catch (IOException e) {
            message = "could not write: " + e.getMessage();
        }
        refresh();
    }

    private void message(String m) {
        message = m;
    }

    private void refresh() {
        status.setText(session.status() + (message.isEmpty() ? "" : "   |   " + message));
        canvas.repaint();
        canvas.requestFocusInWindow();
    }

    private BufferedImage image(TaggingSession.Clip c) {
        return cache.computeIfAbsent(c.name(), k -> images.apply(c));
    }

    /** Draws the shown clip and maps between canvas and image coordinates (the clip's ROI fills it). */
    private final class Canvas extends JComponent {
        private static final long serialVersionUID = 1L;

        private double[] view() {
            Box roi = session.current().recording().roi();
            double s = Math.min(getWidth() / (double) roi.w(), getHeight() / (double) roi.h());
            double ox = (getWidth() - s * roi.w()) / 2;
            double oy = (getHeight() - s * roi.h()) / 2;
            return new double[] {s, ox, oy, roi.x(), roi.y(), roi.w(), roi.h()};
        }

        double[] toImage(int cx, int cy) {
            double[] v = view();
            return new double[] {(cx - v[1]) / v[0] + v[3], (cy - v[2]) / v[0] + v[4]};
        }

        int[] toCanvas(double x, double y) {
            double[] v = view();
            return new int[] {(int) Math.round((x - v[3]) * v[0] + v[1]), (int) Math.round((y - v[4]) * v[0] + v[2])};
        }

        @Override
        protected void paintComponent(Graphics g0) {
            Graphics2D g = (Graphics2D) g0.create();
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setColor(Color.DARK_GRAY);
            g.fillRect(0, 0, getWidth(), getHeight());
            TaggingSession.Clip c = session.current();
            double[] v = view();
            BufferedImage img = image(c);
            int[] a = toCanvas(v[3], v[4]);
            int[] b = toCanvas(v[3] + v[5], v[4] + v[6]);
            if (img != null) {
                g.drawImage(img, a[0], a[1], b[0], b[1], (int) v[3], (int) v[4], (int) (v[3] + v[5]), (int) (v[4] + v[6]),
                        null);
            } else {
                g.setColor(Color.GRAY);
                g.fillRect(a[0], a[1], b[0] - a[0], b[1] - a[1]);
            }
            CentreLineFrame f = c.shown();
            g.setFont(g.getFont().deriveFont(Font.BOLD, 16f));
            if (f == null) {
                g.setColor(Color.ORANGE);
                g.drawString("no frame of this clip has a centre line — press S to skip", 20, 30);
                g.dispose();
                return;
            }
            Spine p = f.pathPx();
            Path2D line = new Path2D.Double();
            for (int i = 0; i < p.size(); i++) {
                int[] q = toCanvas(p.x(i) + 0.5, p.y(i) + 0.5);
                if (i == 0) {
                    line.moveTo(q[0], q[1]);
                } else {
                    line.lineTo(q[0], q[1]);
                }
            }
            g.setStroke(new BasicStroke(2f));
            g.setColor(Color.YELLOW);
            g.draw(line);
            mark(g, p.x(0), p.y(0), new Color(0x22cc22), "1");
            mark(g, p.x(p.size() - 1), p.y(p.size() - 1), Color.CYAN, "2");
            HeadTag t = c.recording().headTag();
            if (t != null) {
                int[] q = toCanvas(t.xPx() + 0.5, t.yPx() + 0.5);
                g.setColor(Color.RED);
                g.setStroke(new BasicStroke(3f));
                g.drawOval(q[0] - 14, q[1] - 14, 28, 28);
                g.drawString("head (" + t.source().name().toLowerCase(java.util.Locale.ROOT) + ")", q[0] + 18, q[1] + 20);
            }
            g.setColor(Color.WHITE);
            String worm = c.recording().provenance().get("worm");
            g.drawString(c.name() + (worm == null ? "" : "  —  worm " + worm.split(" ", 2)[0] + " of the plate, in yellow")
                    + "  —  frame " + f.index(), 12, 22);
            g.dispose();
        }

        private void mark(Graphics2D g, double x, double y, Color col, String label) {
            int[] q = toCanvas(x + 0.5, y + 0.5);
            g.setColor(col);
            g.fillOval(q[0] - 7, q[1] - 7, 14, 14);
            g.setColor(Color.BLACK);
            g.drawString(label, q[0] - 4, q[1] + 6);
            g.setColor(col);
            g.drawString(label, q[0] + 10, q[1] - 8);
        }
    }
}
