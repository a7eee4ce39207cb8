package org.wormsim.replay;

import java.util.List;

/**
 * A simulated centroid path against the real one, frame by frame, in body lengths: the distance
 * between them as placed (the replay starts where the real worm does) and after the best rigid
 * alignment of the simulated path onto the real one, the rotation and translation that minimise
 * the summed squared distance (2D Kabsch: centre both paths, rotate by
 * θ = atan2(Σ a × b, Σ a · b); Kabsch 1976). With {@code mirrored} allowed the mirror image of the
 * simulated path is tried too, for angles whose sign convention is unknown (a kymogram's).
 *
 * @param meanPlacedL mean distance as placed, L
 * @param endPlacedL distance at the last frame as placed, L
 * @param meanAlignedL mean distance after the alignment, L
 * @param endAlignedL distance at the last frame after it, L
 * @param mirrorUsed whether the alignment used the mirror image
 * @param aligned the simulated path after the alignment, (x, y) per frame, L
 */
public record PathComparison(double meanPlacedL, double endPlacedL, double meanAlignedL, double endAlignedL,
        boolean mirrorUsed, List<double[]> aligned) {
    public PathComparison {
        aligned = aligned.stream().map(double[]::clone).toList();
    }

    /** Compares {@code sim} with {@code real}, frame by frame (equally long, ≥ 1 frame). */
    public static PathComparison of(List<double[]> real, List<double[]> sim, boolean mirrored) {
        if (real.size() != sim.size() || real.isEmpty()) {
            throw new IllegalArgumentException("paths of " + real.size() + " and " + sim.size() + " frames");
        }
        double[] placed = distances(real, sim);
        PathComparison best = null;
        for (int m = 0; m < (mirrored ? 2 : 1); m++) {
            List<double[]> a = align(real, sim, m == 1);
            double[] d = distances(real, a);
            PathComparison c = new PathComparison(mean(placed), placed[placed.length - 1], mean(d), d[d.length - 1], m == 1, a);
            if (best == null || c.meanAlignedL < best.meanAlignedL) {
                best = c;
            }
        }
        return best;
    }

    private static List<double[]> align(List<double[]> real, List<double[]> sim, boolean mirror) {
        int n = real.size();
        double rx = 0;
        double ry = 0;
        double sx = 0;
        double sy = 0;
        for (int i = 0; i < n; i++) {
            rx += real.get(i)[0] / n;
            ry += real.get(i)[1] / n;
            sx += sim.get(i)[0] / n;
            sy += mirror(sim.get(i), mirror) / n;
        }
        double dot = 0;
        double cross = 0;
        for (int i = 0; i < n; i++) {
            double ax = sim.get(i)[0] - sx;
            double ay = mirror(sim.get(i), mirror) - sy;
            double bx = real.get(i)[0] - rx;
            double by = real.get(i)[1] - ry;
            dot += ax * bx + ay * by;
            cross += ax * by - ay * bx;
        }
        double th = Math.atan2(cross, dot);
        double c = Math.cos(th);
        double s = Math.sin(th);
        List<double[]> out = new java.util.ArrayList<>(n);
        for (double[] p : sim) {
            double ax = p[0] - sx;
            double ay = mirror(p, mirror) - sy;
            out.add(new double[] {rx + c * ax - s * ay, ry + s * ax + c * ay});
        }
        return out;
    }

    private static double mirror(double[] p, boolean mirror) {
        return mirror ? -p[1] : p[1];
    }

    private static double[] distances(List<double[]> a, List<double[]> b) {
        double[] d = new double[a.size()];
        for (int i = 0; i < d.length; i++) {
            d[i] = Math.hypot(a.get(i)[0] - b.get(i)[0], a.get(i)[1] - b.get(i)[1]);
        }
        return d;
    }

    private static double mean(double[] d) {
        double s = 0;
        for (double v : d) {
            s += v;
        }
        return s / d.length;
    }
}
