package org.wormsim.fit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.WormConfig;

/**
 * The parameters a fit changes, over a base configuration that holds everything else (defaults,
 * {@code --preset}, {@code --config}, {@code --set}). A point is a vector u ∈ [0, 1]^d, one
 * coordinate per {@link FreeParameter}; {@link #tree} turns it into a model tree:
 * <ul>
 * <li>a model key takes the parameter's value;</li>
 * <li>the CPG period {@value #PERIOD} (λ·Δt, ms) is a coordinate, not a key: the interval becomes
 * period / λ. The frequency 1/(λΔt) then depends on one coordinate only, so changing the whole
 * number λ does not also throw the frequency off (docs/FIT.md, "Free parameters");</li>
 * <li>if any weight knot ({@code cpg.weights@jK}) is free, the whole weight profile comes from the
 * knots ({@link WeightProfile}), knots not freed keeping the base profile's value at their joint;</li>
 * <li>if the cuticle stiffness is free and the pressure torque is not, the pressure follows it in
 * proportion (the paper ties them: k_p = 0.2 k_s θ_max).</li>
 * </ul>
 * Every key and both bounds are checked against the model when the space is built, so a bad
 * {@code --free} is reported before any simulation runs.
 */
public final class ParameterSpace {
    static final String STIFFNESS = "muscles.cuticleStiffnessNmPerRad";
    static final String PRESSURE = "muscles.pressureNm";
    /** The CPG period λ·Δt, ms: a fit coordinate, not a model key (the interval follows as period / λ). */
    public static final String PERIOD = "cpg.periodMs";
    static final String INTERVAL = "cpg.intervalMs";
    static final String WAVELENGTH = "cpg.wavelengthJoints";
    private static final String WEIGHTS = "cpg.weights";

    private final ObjectNode base;
    private final List<FreeParameter> params;
    private final int joints;
    private final int[] knotJoints;
    private final boolean knotsFree;

    public ParameterSpace(ObjectNode base, List<FreeParameter> params) {
        if (params.isEmpty()) {
            throw new InputException("--free: nothing to fit");
        }
        this.base = base.deepCopy();
        this.params = List.copyOf(params);
        this.joints = ConfigLoader.get(base, WEIGHTS).size();
        this.knotJoints = WeightProfile.knotJoints(joints);
        boolean knots = false;
        List<String> seen = new ArrayList<>();
        for (FreeParameter p : params) {
            if (seen.contains(p.key())) {
                throw new InputException("--free " + p.key() + ": given twice");
            }
            seen.add(p.key());
            knots |= checkKey(p);
        }
        this.knotsFree = knots;
        for (FreeParameter p : params) {
            for (double bound : new double[] {p.lo(), p.hi()}) {
                double[] u = start();
                u[params.indexOf(p)] = p.unit(bound);
                try {
                    config(u);
                } catch (ConfigException e) {
                    throw new InputException("--free " + p + ": the model does not accept " + bound + " (" + e.getMessage() + ")");
                }
            }
        }
    }

    /**
     * The documented default free set (docs/FIT.md) around the parameters {@code paper}: CPG
     * period and wavelength (and so the interval), the five weight knots, cuticle stiffness, damping and the
     * agar's two coefficients of the law {@code law} (Coulomb friction or film drag; none when
     * {@code immersed}: a fluid's drag is set by its viscosity, which is known). Muscle strength
     * is held: the motion is overdamped, so scaling every force and friction together leaves the gait
     * unchanged and one of them must set the scale; the paper's F_max does ({@link #muscleStrength}
     * frees it).
     */
    public static List<FreeParameter> defaults(WormConfig paper, AgarLaw law, boolean immersed) {
        List<FreeParameter> p = new ArrayList<>();
        p.add(new FreeParameter(PERIOD, 1000, 5000, true, false));
        p.add(new FreeParameter(WAVELENGTH, 12, 32, false, true));
        for (int j : WeightProfile.knotJoints(paper.body().jointCount())) {
            p.add(new FreeParameter(WeightProfile.key(j), 0, 1, false, false));
        }
        p.add(relative(STIFFNESS, paper.muscles().cuticleStiffnessNmPerRad(), 0.3, 3));
        p.add(relative("muscles.dampingNmsPerRad", paper.muscles().dampingNmsPerRad(), 0.3, 3));
        if (immersed) {
            return p;
        }
        if (law == AgarLaw.COULOMB) {
            p.add(new FreeParameter("environment.friction.lateral", 1, 20, true, false));
            p.add(new FreeParameter("environment.friction.axial", 0.02, 1, true, false));
        } else {
            p.add(relative("environment.film.lateralDragNsPerM2", paper.environment().film().lateralDragNsPerM2(), 0.1, 10));
            p.add(relative("environment.film.axialDragNsPerM2", paper.environment().film().axialDragNsPerM2(), 0.1, 10));
        }
        return p;
    }

    /**
     * The parameters a fit frees: {@code defaults} (none when null), then each of {@code free}
     * (added, or replacing a default of the same key), then each of {@code fix} removed. The CPG's
     * period ({@value #PERIOD}) and interval ({@value #INTERVAL}) are one degree of freedom, so
     * freeing one of them removes the other from the defaults.
     *
     * @throws InputException when a key of {@code fix} is not free
     */
    public static List<FreeParameter> choose(List<FreeParameter> defaults, List<FreeParameter> free, List<String> fix) {
        Map<String, FreeParameter> m = new LinkedHashMap<>();
        if (defaults != null) {
            for (FreeParameter p : defaults) {
                m.put(p.key(), p);
            }
        }
        for (FreeParameter p : free) {
            if (p.key().equals(INTERVAL)) {
                m.remove(PERIOD);
            } else if (p.key().equals(PERIOD)) {
                m.remove(INTERVAL);
            }
            m.put(p.key(), p);
        }
        for (String k : fix) {
            if (m.remove(k) == null) {
                throw new InputException("--fix " + k + ": not a free parameter (free: " + String.join(", ", m.keySet()) + ")");
            }
        }
        return new ArrayList<>(m.values());
    }

    /** Muscle strength from 0.5× to 3× the paper's, on a logarithmic scale (the robustness box's range). */
    public static FreeParameter muscleStrength(WormConfig paper) {
        return relative("muscles.fMaxNm", paper.muscles().fMaxNm(), 0.5, 3);
    }

    /** A log-scale parameter from {@code lo}× to {@code hi}× a reference value. */
    private static FreeParameter relative(String key, double ref, double lo, double hi) {
        return new FreeParameter(key, FreeParameter.significant(lo * ref), FreeParameter.significant(hi * ref), true, false);
    }

    public List<FreeParameter> parameters() {
        return params;
    }

    public int dimension() {
        return params.size();
    }

    /** The base configuration's point, clamped into the bounds: where the search starts. */
    public double[] start() {
        double[] u = new double[params.size()];
        for (int i = 0; i < u.length; i++) {
            FreeParameter p = params.get(i);
            u[i] = p.unit(baseValue(p.key()));
        }
        return u;
    }

    /** The base configuration's value of every free parameter, by key (not clamped, not rounded). */
    public Map<String, Double> baseValues() {
        Map<String, Double> m = new LinkedHashMap<>();
        for (FreeParameter p : params) {
            m.put(p.key(), baseValue(p.key()));
        }
        return m;
    }

    /** The parameter values at {@code u}, by key, as the model receives them. */
    public Map<String, Double> values(double[] u) {
        Map<String, Double> m = new LinkedHashMap<>();
        for (int i = 0; i < params.size(); i++) {
            m.put(params.get(i).key(), params.get(i).value(u[i]));
        }
        return m;
    }

    /** The model tree at {@code u}: the base with the free values (and what follows them) set. */
    public ObjectNode tree(double[] u) {
        ObjectNode t = base.deepCopy();
        Map<String, Double> v = values(u);
        double[] knots = new double[knotJoints.length];
        for (int i = 0; i < knots.length; i++) {
            knots[i] = v.getOrDefault(WeightProfile.key(knotJoints[i]), baseValue(WeightProfile.key(knotJoints[i])));
        }
        if (knotsFree) {
            ArrayNode w = Json.mapper().createArrayNode();
            for (double x : WeightProfile.weights(knotJoints, knots, joints)) {
                w.add(FreeParameter.significant(x));
            }
            ((ObjectNode) t.get("cpg")).set("weights", w);
        }
        for (Map.Entry<String, Double> e : v.entrySet()) {
            if (!e.getKey().contains("@") && !e.getKey().equals(PERIOD)) {
                ConfigLoader.set(t, e.getKey(), Json.mapper().getNodeFactory().numberNode(e.getValue()));
            }
        }
        if (v.containsKey(PERIOD)) {
            double interval = FreeParameter.significant(v.get(PERIOD) / ConfigLoader.get(t, WAVELENGTH).asDouble());
            ConfigLoader.set(t, INTERVAL, Json.mapper().getNodeFactory().numberNode(interval));
        }
        if (v.containsKey(STIFFNESS) && !v.containsKey(PRESSURE)) {
            double ratio = v.get(STIFFNESS) / ConfigLoader.get(base, STIFFNESS).asDouble();
            double kp = FreeParameter.significant(ConfigLoader.get(base, PRESSURE).asDouble() * ratio);
            ConfigLoader.set(t, PRESSURE, Json.mapper().getNodeFactory().numberNode(kp));
        }
        return t;
    }

    /** The configuration at {@code u}. */
    public WormConfig config(double[] u) {
        return ModelConfigs.loader().bind(tree(u));
    }

    private double baseValue(String key) {
        if (key.equals(PERIOD)) {
            return ConfigLoader.get(base, WAVELENGTH).asDouble() * ConfigLoader.get(base, INTERVAL).asDouble();
        }
        int at = key.indexOf("@j");
        if (at >= 0) {
            return ConfigLoader.get(base, WEIGHTS).get(Integer.parseInt(key.substring(at + 2)) - 1).asDouble();
        }
        return ConfigLoader.get(base, key).asDouble();
    }

    /** Checks that {@code p} names a numeric model value or a knot; returns whether it is a knot. */
    private boolean checkKey(FreeParameter p) {
        String key = p.key();
        if (key.startsWith(WEIGHTS + "@j")) {
            int j;
            try {
                j = Integer.parseInt(key.substring(WEIGHTS.length() + 2));
            } catch (NumberFormatException e) {
                throw new InputException("--free " + key + ": a weight knot is cpg.weights@jK, K one of " + knotList());
            }
            if (java.util.Arrays.stream(knotJoints).noneMatch(k -> k == j)) {
                throw new InputException("--free " + key + ": no knot at joint " + j + " (knots: " + knotList() + ")");
            }
            return true;
        }
        if (key.equals(PERIOD) || key.equals(INTERVAL)) {
            String other = key.equals(PERIOD) ? INTERVAL : PERIOD;
            if (params.stream().anyMatch(q -> q.key().equals(other))) {
                throw new InputException("--free " + key + ": cannot free both " + PERIOD + " and " + INTERVAL
                        + " (the period is λ·Δt); --fix one of them");
            }
            if (key.equals(PERIOD)) {
                return false;
            }
        }
        JsonNode n;
        try {
            n = ConfigLoader.get(base, key);
        } catch (ConfigException e) {
            throw new InputException("--free " + key + ": unknown model key");
        }
        if (!n.isNumber()) {
            throw new InputException("--free " + key + ": not a single number in the model");
        }
        if (key.startsWith(WEIGHTS) && params.stream().anyMatch(q -> q.key().startsWith(WEIGHTS + "@"))) {
            throw new InputException("--free " + key + ": cannot free single weights and weight knots together");
        }
        return false;
    }

    private String knotList() {
        return java.util.Arrays.toString(knotJoints);
    }
}
