package org.wormsim.clip;

import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.skeleton.Spine;

/**
 * The end of a clean path that runs along something thinner than the worm ({@link
 * LearnedBody#thinEnd}): the arc fractions [0, {@code fraction}] of the path when {@code atFirst},
 * else [1 − {@code fraction}, 1]. The silhouette's pixels along it (those whose nearest path point
 * lies in it) are not the worm's, so the pose fit need not cover them ({@link #pixelsToCover});
 * the silhouette itself is kept, for the fit's line may still end there.
 */
record ThinEnd(boolean atFirst, double fraction) {
    ThinEnd {
        if (!(fraction > 0 && fraction < 1)) {
            throw new IllegalArgumentException("a thin end's fraction lies in (0, 1), got " + fraction);
        }
    }

    /** The silhouette of the ok frame {@code a} less the pixels along this end of its path; {@code roi} places its box. */
    BinaryImage pixelsToCover(FrameAnalysis a, Box roi) {
        Spine p = a.pathPx();
        double[] arc = new double[p.size()];
        for (int i = 1; i < p.size(); i++) {
            arc[i] = arc[i - 1] + Math.hypot(p.x(i) - p.x(i - 1), p.y(i) - p.y(i - 1));
        }
        double total = Math.max(1e-9, arc[arc.length - 1]);
        BinaryImage m = a.mask();
        double ox = roi.x() + a.maskBox().x();
        double oy = roi.y() + a.maskBox().y();
        double[] px = new double[p.size()];
        double[] py = new double[p.size()];
        for (int i = 0; i < p.size(); i++) {
            px[i] = p.x(i) - ox;
            py[i] = p.y(i) - oy;
        }
        boolean[] keep = new boolean[m.width() * m.height()];
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (!m.get(x, y)) {
                    continue;
                }
                int nearest = 0;
                double best = Double.MAX_VALUE;
                for (int i = 0; i < px.length; i++) {
                    double dx = px[i] - x;
                    double dy = py[i] - y;
                    double d = dx * dx + dy * dy;
                    if (d < best) {
                        best = d;
                        nearest = i;
                    }
                }
                double f = arc[nearest] / total;
                keep[y * m.width() + x] = atFirst ? f > fraction : f < 1 - fraction;
            }
        }
        return BinaryImage.wrap(m.width(), m.height(), keep);
    }
}
