package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * The pixels a thin end leaves for the pose fit to cover: every silhouette pixel whose nearest path
 * point (the first of equal ones, in path order) lies off the thin run, checked against that rule
 * taken point by point for every pixel, on wavy paths over random silhouettes, with ties made
 * common by paths on whole pixels.
 */
class ThinEndCoverTest {
    private static boolean[] byNearestPoint(FrameAnalysis a, Box roi, ThinEnd end) {
        Spine p = a.pathPx();
        double[] arc = new double[p.size()];
        for (int i = 1; i < p.size(); i++) {
            arc[i] = arc[i - 1] + Math.hypot(p.x(i) - p.x(i - 1), p.y(i) - p.y(i - 1));
        }
        double total = Math.max(1e-9, arc[arc.length - 1]);
        BinaryImage m = a.mask();
        double ox = roi.x() + a.maskBox().x();
        double oy = roi.y() + a.maskBox().y();
        boolean[] keep = new boolean[m.width() * m.height()];
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (!m.get(x, y)) {
                    continue;
                }
                int nearest = 0;
                double best = Double.MAX_VALUE;
                for (int i = 0; i < p.size(); i++) {
                    double dx = p.x(i) - ox - x;
                    double dy = p.y(i) - oy - y;
                    if (dx * dx + dy * dy < best) {
                        best = dx * dx + dy * dy;
                        nearest = i;
                    }
                }
                double f = arc[nearest] / total;
                keep[y * m.width() + x] = end.atFirst() ? f > end.fraction() : f < 1 - end.fraction();
            }
        }
        return keep;
    }

    @Test
    void thePixelsLeftAreThoseWhoseNearestPathPointIsOffTheThinRun() {
        Random rnd = new Random(5);
        for (int trial = 0; trial < 120; trial++) {
            int w = 20 + rnd.nextInt(60);
            int h = 20 + rnd.nextInt(60);
            boolean[] set = new boolean[w * h];
            for (int i = 0; i < set.length; i++) {
                set[i] = rnd.nextDouble() < 0.6;
            }
            int n = 3 + rnd.nextInt(60);
            double[] xy = new double[2 * n];
            for (int i = 0; i < n; i++) {
                double t = i / (double) (n - 1);
                xy[2 * i] = 5 + t * (w + 10) + (trial % 2 == 0 ? 0 : rnd.nextDouble());
                xy[2 * i + 1] = 5 + h / 2.0 + h / 3.0 * Math.sin(6 * t + trial);
                if (trial % 2 == 0) {
                    xy[2 * i + 1] = Math.round(xy[2 * i + 1]);
                    xy[2 * i] = Math.round(xy[2 * i]);
                }
            }
            Box roi = new Box(3, 4, 500, 500);
            Box maskBox = new Box(2, 1, w, h);
            FrameAnalysis a = new FrameAnalysis(FrameStatus.OK, Spine.of(xy), maskBox, BinaryImage.of(w, h, set), null, null,
                    new double[] {1, 1}, new double[FrameAnalysis.PROFILE]);
            ThinEnd end = new ThinEnd(trial % 3 != 0, 0.02 + 0.5 * rnd.nextDouble() * 0.95);
            BinaryImage got = end.pixelsToCover(a, roi);
            boolean[] want = byNearestPoint(a, roi, end);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    assertEquals(want[y * w + x], got.get(x, y), "trial " + trial + ", pixel (" + x + ", " + y + ")");
                }
            }
        }
    }
}
