package org.wormsim.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.Stats;
import org.wormsim.io.FeatureTables.Named;
import org.wormsim.skeleton.LengthUnit;

/**
 * Simulation against video, feature by feature. Each side's value of a feature is the mean over
 * that side's clips of the clip's value: for a per-frame feature its mean over frames (for bend
 * and angular velocity also the mean of |x|, rows named {@code …|abs|}), for a clip-level feature
 * the value itself. Two unit-free rows are added, so that clips in pixels can be compared with
 * clips in µm: forward velocity and speed in body lengths per second (each clip's mean divided by
 * its mean length). The difference is simulation − video; the relative difference is that over
 * |video|, in %.
 */
public final class Comparison {
    /** One table row; NaN where a side lacks the feature. */
    public record Row(String feature, double simulation, double video) {
        public double difference() {
            return simulation - video;
        }

        public double relativePercent() {
            return 100 * difference() / Math.abs(video);
        }
    }

    private final List<Named> sim;
    private final List<Named> video;
    private final List<Row> rows;

    public Comparison(List<Named> sim, List<Named> video) {
        if (sim.isEmpty() || video.isEmpty()) {
            throw new IllegalArgumentException("need at least one simulation and one video clip");
        }
        this.sim = List.copyOf(sim);
        this.video = List.copyOf(video);
        Map<String, Double> s = sideValues(sim);
        Map<String, Double> v = sideValues(video);
        Set<String> names = new LinkedHashSet<>(s.keySet());
        names.addAll(v.keySet());
        List<Row> r = new ArrayList<>();
        for (String n : names) {
            r.add(new Row(n, s.getOrDefault(n, Double.NaN), v.getOrDefault(n, Double.NaN)));
        }
        this.rows = List.copyOf(r);
    }

    public List<Named> simulation() {
        return sim;
    }

    public List<Named> video() {
        return video;
    }

    public List<Row> rows() {
        return rows;
    }

    /** Whether every clip on both sides is in µm (else lengths are compared in body lengths). */
    public boolean allInMicrometres() {
        return sim.stream().allMatch(n -> n.features().unit() == LengthUnit.UM)
                && video.stream().allMatch(n -> n.features().unit() == LengthUnit.UM);
    }

    private static Map<String, Double> sideValues(List<Named> clips) {
        Map<String, List<Double>> acc = new LinkedHashMap<>();
        for (Named n : clips) {
            for (Map.Entry<String, Double> e : clipValues(n.features()).entrySet()) {
                acc.computeIfAbsent(e.getKey(), k -> new ArrayList<>()).add(e.getValue());
            }
        }
        Map<String, Double> out = new LinkedHashMap<>();
        acc.forEach((k, v) -> out.put(k, Stats.of(v.stream().mapToDouble(Double::doubleValue).toArray()).mean()));
        return out;
    }

    /** One clip's values, keyed as in the table. */
    static Map<String, Double> clipValues(ClipFeatures f) {
        Map<String, Double> m = new LinkedHashMap<>();
        double len = f.meanLengthUm();
        m.put("forward_velocity_body_lengths_per_s", f.meanForwardSpeedUmPerS() / len);
        m.put("speed_body_lengths_per_s", f.meanSpeedUmPerS() / len);
        m.putAll(f.clipValues());
        for (Map.Entry<String, Stats> e : f.stats().entrySet()) {
            m.put(e.getKey(), e.getValue().mean());
            if (e.getKey().startsWith("bend_") || e.getKey().startsWith("angvel_")) {
                m.put(e.getKey() + " |abs|", e.getValue().meanAbs());
            }
        }
        return m;
    }
}
