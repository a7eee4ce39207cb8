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
        boolean[] thin = new boolean[p.size()];
        int thinFrom = thin.length;
        int thinTo = -1;
        for (int i = 0; i < thin.length; i++) {
            double f = arc[i] / total;
            thin[i] = !(atFirst ? f > fraction : f < 1 - fraction);
            if (thin[i]) {
                thinFrom = Math.min(thinFrom, i);
                thinTo = i;
            }
        }
        boolean[] keep = new boolean[m.width() * m.height()];
        int hint = 0;
        for (int y = 0; y < m.height(); y++) {
            for (int x = 0; x < m.width(); x++) {
                if (!m.get(x, y)) {
                    continue;
                }
                double nearThin = Double.MAX_VALUE;
                for (int i = thinFrom; i <= thinTo; i++) {
                    nearThin = Math.min(nearThin, squared(px[i] - x, py[i] - y));
                }
                int witness = witness(px, py, thin, x, y, nearThin, hint);
                if (witness >= 0) {
                    hint = witness;
                    keep[y * m.width() + x] = true;
                }
            }
        }
        return BinaryImage.wrap(m.width(), m.height(), keep);
    }

    /**
     * A path point off the thin end that is nearer to (x, y) than every point on it, {@code
     * nearThin} their least squared distance, or −1: so the pixel's nearest point (the first of
     * equal ones, in path order) is off the thin end. A thin run at the first end comes before the
     * others in path order and wins a tie, one at the last end loses it. {@code hint} is looked at
     * first (the last pixel's witness, which its neighbours mostly share).
     */
    private int witness(double[] px, double[] py, boolean[] thin, int x, int y, double nearThin, int hint) {
        for (int k = -1; k < px.length; k++) {
            int i = k < 0 ? hint : k;
            if (thin[i]) {
                continue;
            }
            double d = squared(px[i] - x, py[i] - y);
            if (atFirst ? d < nearThin : d <= nearThin) {
                return i;
            }
        }
        return -1;
    }

    private static double squared(double dx, double dy) {
        return dx * dx + dy * dy;
    }
}
