package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;

class StageMotionTest {
    private static final int W = 200;
    private static final int H = 150;

    /** A smooth random agar texture, large enough to crop shifted frames from. */
    private static int[] texture(long seed, int w, int h) {
        Random rnd = new Random(seed);
        double[] n = new double[w * h];
        for (int i = 0; i < n.length; i++) {
            n[i] = rnd.nextGaussian();
        }
        int[] t = new int[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double s = 0;
                int c = 0;
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = Math.min(w - 1, Math.max(0, x + dx));
                        int yy = Math.min(h - 1, Math.max(0, y + dy));
                        s += n[yy * w + xx];
                        c++;
                    }
                }
                t[y * w + x] = (int) Math.round(170 + 12 * s / c);
            }
        }
        return t;
    }

    /** The plate seen with the image origin at plate (ox, oy), and a dark worm bar at image (wx, wy). */
    private static GrayImage frame(int[] plate, int pw, int ox, int oy, Box worm) {
        byte[] p = new byte[W * H];
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int v = plate[(y + oy) * pw + x + ox];
                if (worm.x() <= x && x < worm.right() && worm.y() <= y && y < worm.bottom()) {
                    v = 60;
                }
                p[y * W + x] = (byte) v;
            }
        }
        return GrayImage.wrap(W, H, p);
    }

    @Test
    void backgroundShiftIsFoundWhileTheWormMovesTheOtherWay() {
        int pw = W + 40;
        int[] plate = texture(7, pw, H + 40);
        Box worm0 = new Box(60, 60, 70, 8);
        Box worm1 = new Box(52, 66, 70, 8);
        // camera moves +5 in x and −3 in y over the plate, so the background shifts by (−5, +3)
        GrayImage a = frame(plate, pw, 20, 20, worm0);
        GrayImage b = frame(plate, pw, 25, 17, worm1);

        StageMotion.Shift s = new StageMotion(4).apply(a, b, worm0, worm1);

        assertEquals(-5, s.dx(), 0.2, "dx " + s);
        assertEquals(3, s.dy(), 0.2, "dy " + s);
    }

    @Test
    void stillBackgroundGivesNoShift() {
        int pw = W + 40;
        int[] plate = texture(3, pw, H + 40);
        Box worm0 = new Box(60, 60, 70, 8);
        Box worm1 = new Box(70, 60, 70, 8);
        StageMotion.Shift s = new StageMotion(4).apply(frame(plate, pw, 10, 10, worm0), frame(plate, pw, 10, 10, worm1),
                worm0, worm1);
        assertEquals(0, s.dx(), 0.2, "dx " + s);
        assertEquals(0, s.dy(), 0.2, "dy " + s);
    }
}
