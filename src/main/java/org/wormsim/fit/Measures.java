package org.wormsim.fit;

import java.util.EnumMap;
import java.util.Locale;
import java.util.Map;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.Stats;

/**
 * The objective's features read off a clip's feature summary (the statistics of docs/FEATURES.md
 * that {@code features} writes per clip): the same function serves a target's summary file, a
 * target skeleton measured here, and every simulated run, so both sides are read alike.
 */
final class Measures {
    private Measures() {
    }

    /** Per-frame statistics by column name and clip-level values by name, as {@code features} writes them. */
    record Summary(Map<String, Stats> stats, Map<String, Double> clip, String unit, int joints) {
        static Summary of(ClipFeatures f) {
            return new Summary(f.stats(), f.clipValues(), f.unit().token(), f.jointCount());
        }

        Stats stat(String column) {
            Stats s = stats.get(column);
            return s == null ? new Stats(0, Double.NaN, Double.NaN, Double.NaN, Double.NaN) : s;
        }

        double clipValue(String name) {
            Double v = clip.get(name);
            return v == null ? Double.NaN : v;
        }
    }

    /** Every feature's measured value(s); NaN where the summary lacks it. */
    static Map<Feature, double[]> of(Summary s) {
        Map<Feature, double[]> m = new EnumMap<>(Feature.class);
        m.put(Feature.FREQUENCY, new double[] {s.clipValue("frequency_hz")});
        m.put(Feature.WAVELENGTH, new double[] {s.clipValue("wavelength_body_lengths")});
        m.put(Feature.AMPLITUDE, new double[] {s.stat("amplitude_pct").mean()});
        m.put(Feature.SPEED, new double[] {s.stat("forward_velocity_" + s.unit() + "_per_s").mean()});
        m.put(Feature.SPEED_L, new double[] {s.stat("forward_velocity_" + s.unit() + "_per_s").mean()
                / s.stat("length_" + s.unit()).mean()});
        double[] bend = new double[s.joints()];
        double[] angvel = new double[s.joints()];
        for (int j = 1; j <= s.joints(); j++) {
            bend[j - 1] = s.stat(String.format(Locale.ROOT, "bend_j%02d_rad", j)).sd();
            angvel[j - 1] = s.stat(String.format(Locale.ROOT, "angvel_j%02d_rad_per_s", j)).sd();
        }
        m.put(Feature.BEND, bend);
        m.put(Feature.ANGULAR_VELOCITY, angvel);
        return m;
    }
}
