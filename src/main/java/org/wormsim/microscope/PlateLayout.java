package org.wormsim.microscope;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.wormsim.model.BodyState;

/**
 * Where the worms of a plate lie: one seeded {@link RigidMotion} for each worm's simulated states,
 * chosen in order, worm by worm.
 *
 * <ul>
 * <li>Every worm but the second: {@value #CANDIDATES} candidates, each a random heading and a
 * random centroid among those that keep the whole body of frame 0 inside the field (at least the
 * border margin from the edge); the candidate with the best score wins, the score being the
 * frame-0 distance to the nearest placed worm as a fraction of a body length (capped at 1: the
 * worms spread over the field) plus {@value #STAY_WEIGHT} times the fraction of frames whose
 * centroid stays in the field.</li>
 * <li>The second worm is aimed at the first, so that the plate has a crossing: a random heading
 * and a random frame t in the last three quarters of the clip, and the motion that puts its
 * middle skeleton point at t onto the first worm's middle point at t (their centre lines cross
 * there); accepted when that point lies inside the field at t, the second worm's frame 0 lies
 * whole inside the field, at least two body widths from the first's, and both worms lie whole
 * inside the field at t. After {@value #AIM_TRIES} tries the last aim meeting the first two
 * conditions is taken, and failing that the worm is placed as the others are.</li>
 * </ul>
 *
 * The same worms, fields and seed give the same motions.
 */
final class PlateLayout {
    static final int CANDIDATES = 16;
    static final int AIM_TRIES = 200;
    /** Weight of staying in the field against spreading out, in a candidate's score. */
    static final double STAY_WEIGHT = 0.25;
    /** Keeps the layout's random numbers apart from the texture's, noise's and drift's of the same seed. */
    private static final long SALT = 0x706C6174654CL;

    private PlateLayout() {
    }

    /**
     * @param worms each worm's states, unplaced, as many for each
     * @param views the field of each frame
     * @param marginPx how close to the border a body may come, px
     * @param widthUm body width, µm
     */
    static List<RigidMotion> motions(List<List<BodyState>> worms, List<TopDownView> views, double marginPx,
            double widthUm, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed ^ SALT);
        List<RigidMotion> out = new ArrayList<>(worms.size());
        List<double[]> placed = new ArrayList<>();
        for (int k = 0; k < worms.size(); k++) {
            List<BodyState> w = worms.get(k);
            RigidMotion m = k == 1 ? aimed(w, worms.get(0), out.get(0), views, marginPx, widthUm, rnd) : null;
            if (m == null) {
                m = spread(w, placed, views, marginPx, rnd);
            }
            out.add(m);
            placed.add(points(m.apply(w.get(0))));
        }
        return out;
    }

    /** Each worm's states moved by its motion. */
    static List<List<BodyState>> place(List<List<BodyState>> worms, List<RigidMotion> motions) {
        List<List<BodyState>> out = new ArrayList<>(worms.size());
        for (int k = 0; k < worms.size(); k++) {
            RigidMotion m = motions.get(k);
            out.add(worms.get(k).stream().map(m::apply).toList());
        }
        return out;
    }

    private static RigidMotion spread(List<BodyState> w, List<double[]> placed, List<TopDownView> views,
            double marginPx, SplittableRandom rnd) {
        BodyState first = w.get(0);
        double length = length(first);
        List<double[]> path = w.stream().map(PlateLayout::centroid).toList();
        RigidMotion best = null;
        double bestScore = Double.NEGATIVE_INFINITY;
        for (int c = 0; c < CANDIDATES; c++) {
            RigidMotion m = inField(first, rnd.nextDouble(2 * Math.PI), views.get(0), marginPx, rnd);
            double[] at0 = points(m.apply(first));
            double apart = 1;
            for (double[] p : placed) {
                apart = Math.min(apart, distance(at0, p) / length);
            }
            int stay = 0;
            for (int t = 0; t < w.size(); t++) {
                double[] c0 = path.get(t);
                double[] box = box(views.get(t), 0);
                double x = m.x(c0[0], c0[1]);
                double y = m.y(c0[0], c0[1]);
                stay += x >= box[0] && x <= box[1] && y >= box[2] && y <= box[3] ? 1 : 0;
            }
            double score = apart + STAY_WEIGHT * stay / w.size();
            if (score > bestScore) {
                bestScore = score;
                best = m;
            }
        }
        return best;
    }

    /** Turned by {@code angleRad} about its frame-0 centroid and put at a random centroid keeping frame 0 in the field. */
    private static RigidMotion inField(BodyState s, double angleRad, TopDownView view, double marginPx,
            SplittableRandom rnd) {
        double[] c = centroid(s);
        RigidMotion turn = RigidMotion.turnAbout(angleRad, c[0], c[1], 0, 0);
        double[] p = points(turn.apply(s));
        double x0 = Double.MAX_VALUE;
        double x1 = -Double.MAX_VALUE;
        double y0 = Double.MAX_VALUE;
        double y1 = -Double.MAX_VALUE;
        for (int i = 0; i < p.length; i += 2) {
            x0 = Math.min(x0, p[i]);
            x1 = Math.max(x1, p[i]);
            y0 = Math.min(y0, p[i + 1]);
            y1 = Math.max(y1, p[i + 1]);
        }
        double[] box = box(view, marginPx);
        double x = uniform(box[0] - x0, box[1] - x1, rnd);
        double y = uniform(box[2] - y0, box[3] - y1, rnd);
        return RigidMotion.turnAbout(angleRad, c[0], c[1], x, y);
    }

    private static RigidMotion aimed(List<BodyState> w, List<BodyState> first, RigidMotion firstMotion,
            List<TopDownView> views, double marginPx, double widthUm, SplittableRandom rnd) {
        int n = w.size();
        if (n < 2) {
            return null;
        }
        int mid = w.get(0).segmentCount() / 2;
        int from = Math.max(1, n / 4);
        double[] first0 = points(firstMotion.apply(first.get(0)));
        RigidMotion fallback = null;
        for (int k = 0; k < AIM_TRIES; k++) {
            double angle = rnd.nextDouble(2 * Math.PI);
            int t = from + rnd.nextInt(n - from);
            BodyState f = first.get(t);
            double tx = firstMotion.x(f.point(mid, 0), f.point(mid, 1));
            double ty = firstMotion.y(f.point(mid, 0), f.point(mid, 1));
            double[] box = box(views.get(t), marginPx);
            if (tx < box[0] || tx > box[1] || ty < box[2] || ty > box[3]) {
                continue;
            }
            BodyState s = w.get(t);
            RigidMotion m = RigidMotion.turnAbout(angle, s.point(mid, 0), s.point(mid, 1), tx, ty);
            double[] at0 = points(m.apply(w.get(0)));
            if (!inside(at0, box(views.get(0), marginPx))) {
                continue;
            }
            fallback = m;
            if (distance(at0, first0) >= 2 * widthUm && inside(points(m.apply(s)), box(views.get(t), marginPx))
                    && inside(points(firstMotion.apply(f)), box(views.get(t), marginPx))) {
                return m;
            }
        }
        return fallback;
    }

    /** The field's extent in world µm, {x0, x1, y0, y1}, shrunk by {@code marginPx} on every side. */
    static double[] box(TopDownView v, double marginPx) {
        double hx = ((v.width() - 1) / 2.0 - marginPx) * v.umPerPx();
        double hy = ((v.height() - 1) / 2.0 - marginPx) * v.umPerPx();
        return new double[] {v.centreXUm() - hx, v.centreXUm() + hx, v.centreYUm() - hy, v.centreYUm() + hy};
    }

    private static boolean inside(double[] xy, double[] box) {
        for (int i = 0; i < xy.length; i += 2) {
            if (xy[i] < box[0] || xy[i] > box[1] || xy[i + 1] < box[2] || xy[i + 1] > box[3]) {
                return false;
            }
        }
        return true;
    }

    /** Uniform in [lo, hi]; their middle when the range is empty (a body larger than the field). */
    private static double uniform(double lo, double hi, SplittableRandom rnd) {
        return hi > lo ? lo + (hi - lo) * rnd.nextDouble() : (lo + hi) / 2;
    }

    /** Least distance between the skeleton points of two bodies, µm. */
    static double distance(double[] a, double[] b) {
        double best = Double.MAX_VALUE;
        for (int i = 0; i < a.length; i += 2) {
            for (int j = 0; j < b.length; j += 2) {
                double dx = a[i] - b[j];
                double dy = a[i + 1] - b[j + 1];
                best = Math.min(best, dx * dx + dy * dy);
            }
        }
        return Math.sqrt(best);
    }

    private static double[] points(BodyState s) {
        return s.planarPointsUm();
    }

    private static double[] centroid(BodyState s) {
        double[] p = s.planarPointsUm();
        int m = p.length / 2;
        double x = 0;
        double y = 0;
        for (int i = 0; i < m; i++) {
            x += p[2 * i] / m;
            y += p[2 * i + 1] / m;
        }
        return new double[] {x, y};
    }

    private static double length(BodyState s) {
        double[] p = s.planarPointsUm();
        double l = 0;
        for (int i = 2; i < p.length; i += 2) {
            l += Math.hypot(p[i] - p[i - 2], p[i + 1] - p[i - 1]);
        }
        return l;
    }
}
