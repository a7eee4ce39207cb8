package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;
import org.bytedeco.javacpp.indexer.FloatIndexer;
import org.bytedeco.javacpp.indexer.UByteIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/**
 * {@link BackgroundMap#levels} is the bilinear interpolation its javadoc states (map x = (x + ½)/f − ½,
 * clamped to the map's edge, plus the median correction), computed here directly from the map's
 * pixels, on windows anywhere in the image, touching its edges and covering the columns the map
 * leaves out (width not a multiple of f).
 */
class BackgroundMapTest {
    private static Mat unevenField(int w, int h, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        Mat m = new Mat(h, w, opencv_core.CV_8UC1);
        try (UByteIndexer ix = m.createIndexer()) {
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    double v = 120 + 60.0 * x / w + 30 * Math.sin(3.0 * y / h) + rnd.nextGaussian() * 4;
                    ix.put(y, x, (int) Math.max(0, Math.min(255, Math.round(v))));
                }
            }
        }
        return m;
    }

    private static double expected(BackgroundMap bg, int mw, int mh, int x, int y) {
        int f = bg.factor();
        double u = Math.max(0, Math.min(mw - 1, (x + 0.5) / f - 0.5));
        double v = Math.max(0, Math.min(mh - 1, (y + 0.5) / f - 0.5));
        int i0 = (int) Math.floor(u);
        int j0 = (int) Math.floor(v);
        int i1 = Math.min(mw - 1, i0 + 1);
        int j1 = Math.min(mh - 1, j0 + 1);
        double a = u - i0;
        double b = v - j0;
        double top = bg.mapAt(i0, j0) * (1 - a) + bg.mapAt(i1, j0) * a;
        double bottom = bg.mapAt(i0, j1) * (1 - a) + bg.mapAt(i1, j1) * a;
        return top * (1 - b) + bottom * b + bg.offset();
    }

    @Test
    void levelsAreTheMapInterpolatedBilinearlyOnAnyWindow() {
        int w = 653;
        int h = 487;
        try (Mat img = unevenField(w, h, 7); BackgroundMap bg = BackgroundMap.of(img, 3)) {
            int f = bg.factor();
            assertEquals(10, f, "shorter side 487 / 48");
            int mw = w / f;
            int mh = h / f;
            SplittableRandom rnd = new SplittableRandom(11);
            Box[] windows = new Box[24];
            windows[0] = new Box(0, 0, w, h);
            windows[1] = new Box(w - 37, h - 29, 37, 29);
            windows[2] = new Box(0, h - 5, 9, 5);
            for (int k = 3; k < windows.length; k++) {
                int ww = 1 + rnd.nextInt(200);
                int wh = 1 + rnd.nextInt(200);
                windows[k] = new Box(rnd.nextInt(w - ww + 1), rnd.nextInt(h - wh + 1), ww, wh);
            }
            for (Box win : windows) {
                try (Mat lv = bg.levels(win); FloatIndexer ix = lv.createIndexer()) {
                    assertEquals(win.w(), lv.cols());
                    assertEquals(win.h(), lv.rows());
                    for (int y = 0; y < win.h(); y++) {
                        for (int x = 0; x < win.w(); x++) {
                            double e = expected(bg, mw, mh, win.x() + x, win.y() + y);
                            assertEquals(e, ix.get(y, x), 1e-3, "window " + win + " at " + x + "," + y);
                        }
                    }
                }
            }
        }
    }
}
