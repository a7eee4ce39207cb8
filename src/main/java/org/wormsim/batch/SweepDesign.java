package org.wormsim.batch;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * How a sweep chooses its points. Grid: the Cartesian product of each key's values, the first key
 * varying slowest. Random: each key uniform in [lo, hi]. Latin hypercube (McKay, Beckman &amp;
 * Conover 1979): each key's range cut into {@code samples} equal strata, one point in each, the
 * strata of different keys paired by independent random permutations. Random designs draw from
 * one {@link SplittableRandom} seeded by the spec, key by key in the file's order, so the points
 * depend on the spec alone.
 */
public enum SweepDesign {
    GRID, RANDOM, LHS;

    static SweepDesign named(String s) {
        for (SweepDesign d : values()) {
            if (d.token().equals(s)) {
                return d;
            }
        }
        return null;
    }

    public String token() {
        return name().toLowerCase(Locale.ROOT);
    }

    List<double[]> points(SweepSpec spec) {
        List<String> keys = spec.keys();
        List<double[]> out = new ArrayList<>();
        if (this == GRID) {
            int n = 1;
            for (String k : keys) {
                n *= spec.values().get(k).size();
            }
            for (int i = 0; i < n; i++) {
                double[] p = new double[keys.size()];
                int rest = i;
                for (int j = keys.size() - 1; j >= 0; j--) {
                    List<Double> v = spec.values().get(keys.get(j));
                    p[j] = v.get(rest % v.size());
                    rest /= v.size();
                }
                out.add(p);
            }
            return out;
        }
        int n = spec.samples();
        SplittableRandom rng = new SplittableRandom(spec.seed());
        double[][] cols = new double[keys.size()][n];
        for (int j = 0; j < keys.size(); j++) {
            double lo = spec.ranges().get(keys.get(j))[0];
            double hi = spec.ranges().get(keys.get(j))[1];
            int[] strata = new int[n];
            for (int i = 0; i < n; i++) {
                strata[i] = i;
            }
            if (this == LHS) {
                for (int i = n - 1; i > 0; i--) {
                    int k = rng.nextInt(i + 1);
                    int t = strata[i];
                    strata[i] = strata[k];
                    strata[k] = t;
                }
            }
            for (int i = 0; i < n; i++) {
                double u = rng.nextDouble();
                double f = this == LHS ? (strata[i] + u) / n : u;
                cols[j][i] = lo + (hi - lo) * f;
            }
        }
        for (int i = 0; i < n; i++) {
            double[] p = new double[keys.size()];
            for (int j = 0; j < keys.size(); j++) {
                p[j] = cols[j][i];
            }
            out.add(p);
        }
        return out;
    }
}
