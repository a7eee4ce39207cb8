package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Random;
import org.bytedeco.javacpp.indexer.DoubleIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;
import org.wormsim.base.FrameRange;
import org.wormsim.base.GrayImage;
import org.wormsim.base.Roi;
import org.wormsim.video.FrameSource;
import org.wormsim.video.MatImages;
import org.wormsim.video.SourceFrame;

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

        StageMotion.Shift s;
        try (StageMotion m = new StageMotion(4, 256, W, H)) {
            m.reference(a, worm0);
            s = m.from(b, worm1);
        }

        assertEquals(-5, s.dx(), 0.2, "dx " + s);
        assertEquals(3, s.dy(), 0.2, "dy " + s);
    }

    @Test
    void stillBackgroundGivesNoShift() {
        int pw = W + 40;
        int[] plate = texture(3, pw, H + 40);
        Box worm0 = new Box(60, 60, 70, 8);
        Box worm1 = new Box(70, 60, 70, 8);
        StageMotion.Shift s;
        try (StageMotion m = new StageMotion(4, 256, W, H)) {
            m.reference(frame(plate, pw, 10, 10, worm0), worm0);
            s = m.from(frame(plate, pw, 10, 10, worm1), worm1);
        }
        assertEquals(0, s.dx(), 0.2, "dx " + s);
        assertEquals(0, s.dy(), 0.2, "dy " + s);
    }

    /**
     * Real agar (the Broekmans clip's left panel, 691 × 515, reduced ÷2 by default) shifted by known
     * sub-pixel amounts (Lanczos resampling): each shift is found within 0.25 px and their rms error
     * is at most 0.15 px (docs/ANALYZER.md, "Stage motion"). OpenCV's {@code phaseCorrelate} on the
     * same reduced frames is 1.0 px rms off.
     */
    @Test
    void subPixelShiftsOfRealAgarAreFoundOnTheReducedImage() throws Exception {
        GrayImage agar;
        try (FrameSource src = FrameSource.open(Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi"),
                Roi.parse("25,61,691,515"), Double.NaN, new FrameRange(200, 200))) {
            SourceFrame f = src.next();
            agar = f.image();
        }
        Random rnd = new Random(5);
        double sum2 = 0;
        int n = 20;
        try (Mat full = MatImages.toMat(agar); Rect crop = new Rect(40, 40, 600, 430);
                StageMotion m = new StageMotion(10, 256, 600, 430)) {
            assertEquals(2, m.factor(), "S1's size is reduced by 2");
            m.reference(MatImages.gray(new Mat(full, crop)));
            for (int i = 0; i < n; i++) {
                double tx = rnd.nextDouble() * 16 - 8;
                double ty = rnd.nextDouble() * 16 - 8;
                try (Mat t = new Mat(2, 3, opencv_core.CV_64F); Mat moved = new Mat(); Size size = new Size(full.cols(), full.rows());
                        Scalar border = new Scalar(0.0); DoubleIndexer ti = t.createIndexer()) {
                    ti.put(0, 0, 1, 0, tx);
                    ti.put(1, 0, 0, 1, ty);
                    opencv_imgproc.warpAffine(full, moved, t, size, opencv_imgproc.INTER_LANCZOS4, opencv_core.BORDER_REFLECT, border);
                    StageMotion.Shift s = m.from(MatImages.gray(new Mat(moved, crop)));
                    double e = Math.hypot(s.dx() - tx, s.dy() - ty);
                    assertTrue(e <= 0.25, "shift " + tx + ", " + ty + " measured " + s);
                    sum2 += e * e;
                }
            }
        }
        double rms = Math.sqrt(sum2 / n);
        assertTrue(rms <= 0.15, "rms error " + rms + " px");
        System.out.printf("stage motion on shifted real agar (reduced 2x): rms error %.3f px over %d shifts%n", rms, n);
    }
}
