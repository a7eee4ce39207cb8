package org.wormsim.skeleton;

import java.util.List;

/** Bend angles of centre lines and their correlation, for the tests that compare kymograms with a reference. */
public final class Bends {
    private Bends() {
    }

    /** Signed turn at point k of {@code s} (between segments k−1→k and k→k+1), rad. */
    public static double bend(Spine s, int k) {
        double ax = s.x(k) - s.x(k - 1);
        double ay = s.y(k) - s.y(k - 1);
        double bx = s.x(k + 1) - s.x(k);
        double by = s.y(k + 1) - s.y(k);
        return Math.atan2(ax * by - ay * bx, ax * bx + ay * by);
    }

    /** Pearson's r of paired samples. */
    public static double pearson(List<Double> a, List<Double> b) {
        int n = a.size();
        double ma = a.stream().mapToDouble(Double::doubleValue).sum() / n;
        double mb = b.stream().mapToDouble(Double::doubleValue).sum() / n;
        double sab = 0;
        double saa = 0;
        double sbb = 0;
        for (int i = 0; i < n; i++) {
            sab += (a.get(i) - ma) * (b.get(i) - mb);
            saa += (a.get(i) - ma) * (a.get(i) - ma);
            sbb += (b.get(i) - mb) * (b.get(i) - mb);
        }
        return sab / Math.sqrt(saa * sbb);
    }
}
