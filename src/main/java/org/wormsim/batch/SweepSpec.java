package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.sim.HeadlessRun;

/**
 * A parameter sweep as read from its JSON file: simulated seconds and frame rate per run, the
 * design, and per model key either its values (grid) or its range (random, Latin hypercube),
 * with the number of samples and the seed of those. Every error names the file and the field.
 *
 * @param seconds simulated seconds per run
 * @param fps skeleton frames per simulated second
 * @param design how the runs' points are chosen
 * @param values for a grid, each key's values, in the file's order
 * @param ranges for random and lhs, each key's [lo, hi], in the file's order
 * @param samples runs of a random or lhs design
 * @param seed seed of a random or lhs design
 */
public record SweepSpec(double seconds, double fps, SweepDesign design, Map<String, List<Double>> values,
        Map<String, double[]> ranges, int samples, long seed) {
    private static final Set<String> FIELDS = Set.of("seconds", "fps", "design", "parameters", "samples", "seed");
    /** Most runs one sweep may have. */
    public static final int MAX_RUNS = 100_000;

    /** The swept keys, in the file's order. */
    public List<String> keys() {
        return new ArrayList<>(design == SweepDesign.GRID ? values.keySet() : ranges.keySet());
    }

    public static SweepSpec read(Path file) {
        return parse(file.toString(), Json.readFile(file));
    }

    static SweepSpec parse(String name, JsonNode root) {
        if (root == null || !root.isObject()) {
            throw new InputException(name + ": expected a JSON object with seconds, design and parameters");
        }
        for (Iterator<String> it = root.fieldNames(); it.hasNext();) {
            String f = it.next();
            if (!FIELDS.contains(f)) {
                throw new InputException(name + ": " + f + ": unknown field (known: design, parameters, samples, seed,"
                        + " seconds, fps)");
            }
        }
        double seconds = positive(name, root, "seconds", Double.NaN, HeadlessRun.MAX_SECONDS);
        double fps = positive(name, root, "fps", 25, Double.MAX_VALUE);
        JsonNode d = root.get("design");
        SweepDesign design = d == null ? SweepDesign.GRID : SweepDesign.named(d.asText());
        if (design == null || (d != null && !d.isTextual())) {
            throw new InputException(name + ": design: expected \"grid\", \"random\" or \"lhs\", got " + d);
        }
        JsonNode params = root.get("parameters");
        if (params == null || !params.isObject() || params.isEmpty()) {
            throw new InputException(name + ": parameters: expected an object of model keys, e.g. {\"cpg.intervalMs\": [120, 150]}");
        }
        Map<String, List<Double>> values = new LinkedHashMap<>();
        Map<String, double[]> ranges = new LinkedHashMap<>();
        for (Iterator<Map.Entry<String, JsonNode>> it = params.fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> e = it.next();
            String field = "parameters." + e.getKey();
            JsonNode v = e.getValue();
            if (design == SweepDesign.GRID) {
                if (!v.isArray() || v.isEmpty()) {
                    throw new InputException(name + ": " + field + ": a grid needs a non-empty array of values");
                }
                List<Double> list = new ArrayList<>();
                for (JsonNode x : v) {
                    if (!x.isNumber() || !Double.isFinite(x.asDouble())) {
                        throw new InputException(name + ": " + field + ": not a number: " + x);
                    }
                    list.add(x.asDouble());
                }
                values.put(e.getKey(), List.copyOf(list));
            } else {
                JsonNode lo = v.get("lo");
                JsonNode hi = v.get("hi");
                if (!v.isObject() || v.size() != 2 || lo == null || hi == null || !lo.isNumber() || !hi.isNumber()) {
                    throw new InputException(name + ": " + field + ": a " + design.token()
                            + " design needs {\"lo\": number, \"hi\": number}");
                }
                if (!(lo.asDouble() < hi.asDouble()) || !Double.isFinite(hi.asDouble() - lo.asDouble())) {
                    throw new InputException(name + ": " + field + ": needs lo < hi, got " + lo + " and " + hi);
                }
                ranges.put(e.getKey(), new double[] {lo.asDouble(), hi.asDouble()});
            }
        }
        int samples = 0;
        long seed = 1;
        if (design == SweepDesign.GRID) {
            for (String f : List.of("samples", "seed")) {
                if (root.has(f)) {
                    throw new InputException(name + ": " + f + ": only random and lhs designs take it");
                }
            }
            long n = 1;
            for (List<Double> l : values.values()) {
                n *= l.size();
                if (n > MAX_RUNS) {
                    throw new InputException(name + ": parameters: the grid has more than " + MAX_RUNS + " runs");
                }
            }
        } else {
            JsonNode s = root.get("samples");
            if (s == null || !s.canConvertToInt() || !s.isIntegralNumber() || s.asInt() < 1 || s.asInt() > MAX_RUNS) {
                throw new InputException(name + ": samples: a " + design.token() + " design needs an integer 1-"
                        + MAX_RUNS + ", got " + s);
            }
            samples = s.asInt();
            JsonNode sd = root.get("seed");
            if (sd != null && !sd.isIntegralNumber()) {
                throw new InputException(name + ": seed: expected an integer, got " + sd);
            }
            seed = sd == null ? 1 : sd.asLong();
        }
        return new SweepSpec(seconds, fps, design, values, ranges, samples, seed);
    }

    /** The number at {@code field}, {@code > 0} and {@code <= max} (the bounds simulate applies), or {@code dflt}. */
    private static double positive(String name, JsonNode root, String field, double dflt, double max) {
        JsonNode v = root.get(field);
        if (v == null) {
            if (Double.isNaN(dflt)) {
                throw new InputException(name + ": " + field + ": missing (simulated seconds per run)");
            }
            return dflt;
        }
        if (!v.isNumber() || !(v.asDouble() > 0) || !(v.asDouble() <= max)) {
            throw new InputException(name + ": " + field + ": expected a number > 0"
                    + (max < Double.MAX_VALUE ? " and <= " + (long) max : "") + ", got " + v);
        }
        return v.asDouble();
    }

    /** The points of the design, one per run, each with a value per key in {@link #keys()} order. */
    public List<double[]> points() {
        return design.points(this);
    }

    String describe() {
        return String.format(Locale.ROOT, "%s design, %d keys", design.token(), keys().size());
    }
}
