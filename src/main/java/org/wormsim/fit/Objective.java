package org.wormsim.fit;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.base.InputException;

/**
 * The fit's objective (docs/FIT.md): for every usable feature f of every target t, the mean over
 * its values (one, or one per joint) of z² with z = (simulated − target) / scale, weighted by the
 * feature's weight w_f and averaged:
 *
 * <pre>
 *   J = Σ_t Σ_f w_f · mean(z²) / Σ_t Σ_f w_f
 * </pre>
 *
 * J = 0 is a perfect match and J = 1 means every feature is one scale off. With joints per group
 * k &gt; 1 ({@code fit --joint-group}) a profile is compared as sums over runs of k consecutive
 * joints ({@link Goal#grouped}) instead of joint by joint. A feature the simulated worm did not
 * produce (no wave, so no frequency) counts {@value #MISSING}; a run that failed counts {@value
 * #FAILED} as a whole and is never used as data.
 */
public final class Objective {
    /** J of a run that stopped with a numerical failure. */
    public static final double FAILED = 1e6;
    /** mean z² of a feature the simulated worm did not produce. */
    public static final double MISSING = 1e4;

    /** Default weights: every feature 1, angular velocity ¼ (video tracking noise inflates it, docs/FIT.md). */
    public static Map<Feature, Double> defaultWeights() {
        Map<Feature, Double> w = new EnumMap<>(Feature.class);
        for (Feature f : Feature.values()) {
            w.put(f, f == Feature.ANGULAR_VELOCITY ? 0.25 : 1.0);
        }
        return w;
    }

    /**
     * The default weights with each {@code FEATURE=W} of {@code specs} applied ({@code --weight}).
     *
     * @throws InputException naming the spec that is not a feature and a weight ≥ 0
     */
    public static Map<Feature, Double> weights(List<String> specs) {
        Map<Feature, Double> w = new EnumMap<>(defaultWeights());
        for (String s : specs) {
            int eq = s.indexOf('=');
            Feature f = eq > 0 ? Feature.named(s.substring(0, eq).trim()) : null;
            if (f == null) {
                throw new InputException("--weight " + s + ": expected FEATURE=W with FEATURE one of frequency, wavelength,"
                        + " amplitude, speed, speed_l, bend, angvel, path, turn_lag, turn_duration, turn_depth,"
                        + " turn_reorientation");
            }
            try {
                double v = Double.parseDouble(s.substring(eq + 1).trim());
                if (!(v >= 0) || Double.isInfinite(v)) {
                    throw new NumberFormatException();
                }
                w.put(f, v);
            } catch (NumberFormatException e) {
                throw new InputException("--weight " + s + ": the weight must be a number >= 0");
            }
        }
        return w;
    }

    /**
     * The objective of {@code fit}: {@link #weights} of {@code specs}, profiles in groups of
     * {@code jointsPerGroup} joints ({@code --joint-group}).
     *
     * @throws InputException naming the bad weight, or the group when it is below 1
     */
    public static Objective of(List<String> specs, int jointsPerGroup) {
        if (jointsPerGroup < 1) {
            throw new InputException("--joint-group " + jointsPerGroup + ": must be a whole number >= 1");
        }
        return new Objective(weights(specs), jointsPerGroup);
    }

    /** One term: a target's feature, its weight and mean z². */
    public record Term(String target, Feature feature, double weight, double meanSquaredZ) {
    }

    /** The objective's value and its terms. */
    public record Score(double value, List<Term> terms) {
        public Score {
            terms = List.copyOf(terms);
        }

        static Score failed() {
            return new Score(FAILED, List.of());
        }

        /** Terms as {@code target:feature=z²} for a log line. */
        public String describe() {
            StringBuilder b = new StringBuilder();
            for (Term t : terms) {
                b.append(b.length() == 0 ? "" : " ").append(String.format(Locale.ROOT, "%s:%s=%.3g", t.target(),
                        t.feature().shortName(), t.meanSquaredZ()));
            }
            return b.toString();
        }
    }

    private final Map<Feature, Double> weights;
    private final int jointsPerGroup;

    /** @param weights weight of each feature, ≥ 0; features absent from the map weigh 0 */
    public Objective(Map<Feature, Double> weights) {
        this(weights, 1);
    }

    /**
     * @param weights weight of each feature, ≥ 0; features absent from the map weigh 0
     * @param jointsPerGroup joints summed into one value of a profile, ≥ 1 (1: joint by joint)
     */
    public Objective(Map<Feature, Double> weights, int jointsPerGroup) {
        if (jointsPerGroup < 1) {
            throw new IllegalArgumentException("joints per group must be >= 1");
        }
        this.jointsPerGroup = jointsPerGroup;
        this.weights = new EnumMap<>(Feature.class);
        for (Map.Entry<Feature, Double> e : weights.entrySet()) {
            if (!(e.getValue() >= 0) || !Double.isFinite(e.getValue())) {
                throw new IllegalArgumentException("weight of " + e.getKey().shortName() + " must be >= 0");
            }
            this.weights.put(e.getKey(), e.getValue());
        }
    }

    public double weight(Feature f) {
        return weights.getOrDefault(f, 0.0);
    }

    /** Joints summed into one value of a profile (1: joint by joint). */
    public int jointsPerGroup() {
        return jointsPerGroup;
    }

    /** Whether some target has a usable feature of positive weight. */
    public boolean hasTerms(List<Target> targets) {
        return targets.stream().anyMatch(t -> t.goals().keySet().stream().anyMatch(f -> weight(f) > 0));
    }

    /**
     * Scores simulated measurements against targets.
     *
     * @param measured for each target (same order), the simulated worm's features recorded like it
     */
    public Score score(List<Target> targets, List<Map<Feature, double[]>> measured) {
        List<Term> terms = new ArrayList<>();
        double sum = 0;
        double wsum = 0;
        for (int i = 0; i < targets.size(); i++) {
            Target t = targets.get(i);
            for (Map.Entry<Feature, Goal> g : t.goals().entrySet()) {
                double w = weight(g.getKey());
                if (w == 0) {
                    continue;
                }
                double[] m = measured.get(i).get(g.getKey());
                double z2 = g.getKey().profile() && jointsPerGroup > 1 && m.length == g.getValue().values().length
                        ? g.getValue().grouped(jointsPerGroup).meanSquaredZ(Goal.groupSums(m, jointsPerGroup))
                        : g.getValue().meanSquaredZ(m);
                if (!Double.isFinite(z2)) {
                    z2 = MISSING;
                }
                terms.add(new Term(t.name(), g.getKey(), w, z2));
                sum += w * z2;
                wsum += w;
            }
        }
        return new Score(wsum > 0 ? sum / wsum : 0, terms);
    }
}
