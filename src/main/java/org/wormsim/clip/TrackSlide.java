package org.wormsim.clip;

import java.util.ArrayDeque;
import java.util.Deque;
import org.wormsim.features.Stats;

/**
 * How far a crawling worm slides along its own track from frame to frame, learned from its clean
 * frames. On agar the resistance across the body is about ten times that along it (docs/MODEL.md),
 * so the body moves along its length and hardly sideways, and each frame's line lies close to the
 * previous one slid by one distance s (the rendered turns follow it except where the head
 * sweeps). Inside a closed coil the
 * silhouette cannot show that slide, so a fit there starts from the previous pose slid by the
 * median of the last {@value #RECENT} slides. The slide between two lines is found by a grid
 * search over ±2 segments, 1/50 segment apart (hand-written: one parameter, no library needed).
 */
final class TrackSlide {
    /** Clean-frame slides whose median is the prediction. */
    static final int RECENT = 10;
    private final Deque<Double> recent = new ArrayDeque<>();
    /** The last clean frame's nodes, in the order the slides are counted in, or null. */
    private double[] last;

    /**
     * Takes the next clean frame's nodes (any end order); {@code adjacent} is false when other
     * frames came between it and the last clean frame (a coil, a gap), and the slides seen so far
     * are then forgotten: across a coil the end order they were counted in may not carry over.
     *
     * @return whether {@code nodes} run in the order the slides are counted in
     */
    boolean observe(double[] nodes, boolean adjacent) {
        boolean same = true;
        double[] cur = nodes;
        if (!adjacent) {
            recent.clear();
        }
        if (last != null) {
            double[] turned = Continuity.reversed(nodes);
            same = Continuity.distance(nodes, last) <= Continuity.distance(turned, last);
            cur = same ? nodes : turned;
            if (adjacent) {
                recent.addLast(between(last, cur));
                if (recent.size() > RECENT) {
                    recent.removeFirst();
                }
            }
        }
        last = cur;
        return same;
    }

    /** The predicted slide of the next frame, px, for nodes in the last clean frame's own order ({@code same} from {@link #observe}). */
    double predicted(boolean same) {
        if (recent.isEmpty()) {
            return 0;
        }
        double s = Stats.of(recent.stream().mapToDouble(Double::doubleValue).toArray()).median();
        return same ? s : -s;
    }

    /**
     * The slide s that best carries {@code from} onto {@code to} (same order): the least mean node
     * distance of {@link #slid}(from, s) to {@code to}, px; of equal ones the least s. A slide's sum
     * is abandoned once it exceeds the best so far, or that of no slide, which is tried first: it
     * can no longer win, so the result is that of the whole grid.
     */
    static double between(double[] from, double[] to) {
        double step = length(from) / (from.length / 2 - 1);
        double still = distance(from, 0, step, to, Double.POSITIVE_INFINITY);
        double best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int k = -100; k <= 100; k++) {
            double s = k * step / 50;
            double d = k == 0 ? still : distance(from, s, step, to, Math.min(bestD, Math.nextUp(still)));
            if (d < bestD) {
                bestD = d;
                best = s;
            }
        }
        return best;
    }

    /**
     * {@link Continuity#distance} of {@link #slid}(nodes, s) to {@code to}, the same sums in the same
     * order; or, as soon as the running mean reaches {@code stop}, a value at least {@code stop}.
     */
    private static double distance(double[] nodes, double s, double step, double[] to, double stop) {
        int count = nodes.length / 2 - 1;
        int points = nodes.length / 2;
        double sum = 0;
        for (int i = 0; i <= count; i++) {
            double at = step > 0 ? i + s / step : i;
            int k = Math.max(0, Math.min(count - 1, (int) Math.floor(at)));
            double t = at - k;
            double dx = nodes[2 * k] + t * (nodes[2 * k + 2] - nodes[2 * k]) - to[2 * i];
            double dy = nodes[2 * k + 1] + t * (nodes[2 * k + 3] - nodes[2 * k + 1]) - to[2 * i + 1];
            sum += Math.sqrt(dx * dx + dy * dy);
            if (sum / points >= stop) {
                return sum / points;
            }
        }
        return sum / points;
    }

    /** {@code nodes} (N+1, evenly spaced) slid {@code s} px along their own line, straight on beyond its ends. */
    static double[] slid(double[] nodes, double s) {
        return slid(nodes, s, length(nodes) / (nodes.length / 2 - 1), new double[nodes.length]);
    }

    /** As {@link #slid(double[], double)}, the nodes {@code step} px apart, into {@code out}. */
    private static double[] slid(double[] nodes, double s, double step, double[] out) {
        int count = nodes.length / 2 - 1;
        for (int i = 0; i <= count; i++) {
            double at = step > 0 ? i + s / step : i;
            int k = Math.max(0, Math.min(count - 1, (int) Math.floor(at)));
            double t = at - k;
            out[2 * i] = nodes[2 * k] + t * (nodes[2 * k + 2] - nodes[2 * k]);
            out[2 * i + 1] = nodes[2 * k + 1] + t * (nodes[2 * k + 3] - nodes[2 * k + 1]);
        }
        return out;
    }

    private static double length(double[] nodes) {
        double len = 0;
        for (int k = 0; k + 3 < nodes.length; k += 2) {
            len += Math.hypot(nodes[k + 2] - nodes[k], nodes[k + 3] - nodes[k + 1]);
        }
        return len;
    }
}
