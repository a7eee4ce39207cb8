package org.wormsim.skeleton;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/** Bend angles of centre lines, their correlation, and a reference kymogram, for the tests that compare kymograms. */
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

    /** ElegansBot's kymogram of the Broekmans clip (data/README.md): frame → its 24 joint angles, head first, rad. */
    public static Map<Integer, double[]> elegansBotKymogram() throws IOException {
        Map<Integer, double[]> ref = new HashMap<>();
        for (String line : Files.readAllLines(Path.of("data/broekmans-omega-turn/kymogram_omega-turn.csv")).subList(1, 601)) {
            String[] c = line.split(",");
            double[] v = new double[24];
            for (int j = 0; j < 24; j++) {
                v[j] = Double.parseDouble(c[j + 1]);
            }
            ref.put(Integer.parseInt(c[0]), v);
        }
        return ref;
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
