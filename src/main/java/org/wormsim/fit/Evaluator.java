package org.wormsim.fit;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.wormsim.base.ConfigException;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.replay.ReplayRun;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Evaluates one point of a fit: the configuration at that point is simulated (one run per distinct
 * target frame rate and medium, so that each target is compared with frames sampled like its own
 * and with the worm in the medium it was measured in), the
 * simulated skeletons are cut like each target's, measured by the feature code, and scored by the
 * {@link Objective}; a path target's postures are replayed through the physics at that point and
 * scored by the path error; a turn target's worm is run with the target's reversal and turn
 * ({@link TurnSchedule}) and scored by its first turn event ({@link TurnTargets}). A run that
 * fails numerically, or a point the model rejects, is a failed
 * evaluation with the penalty {@link Objective#FAILED}, never data. Pure function of the point:
 * safe to call from several threads.
 */
public final class Evaluator {
    /** Warm-up of a run in a target's own medium, in periods of its frequency goal. */
    static final int WARMUP_PERIODS = 4;
    /** Measured span of a run in a target's own medium, in periods of its frequency goal. */
    static final int MEASURED_PERIODS = 6;
    /**
     * What a turn target's run leaves unmeasured, s: nothing but its first instant, since the
     * target's reversal and turn are placed on its own clock from 0.
     */
    static final double TURN_WARMUP_S = 1e-6;
    /** The longest run an evaluation may make, s. */
    static final int MAX_RUN_S = 3600;

    /**
     * The simulated run behind every evaluation.
     *
     * @param seconds simulated duration, s
     * @param warmupS frames before this time are not measured (the worm starts straight), s
     */
    public record RunLength(double seconds, double warmupS) {
        public RunLength {
            if (!(seconds > 0) || !(warmupS >= 0) || !(warmupS < seconds) || seconds > MAX_RUN_S) {
                throw new org.wormsim.base.InputException("--seconds/--warmup: need 0 <= warmup < seconds <= 3600, got "
                        + warmupS + " and " + seconds);
            }
        }
    }

    /**
     * One evaluation.
     *
     * @param point the point, in unit-cube coordinates
     * @param values the free parameters' values there
     * @param failure why the run failed, or null
     * @param score the objective and its terms ({@link Objective#FAILED} when failed)
     * @param measured per target, the simulated features (empty when failed)
     */
    public record Evaluation(double[] point, Map<String, Double> values, String failure, Objective.Score score,
            List<Map<Feature, double[]>> measured) {
        public boolean ok() {
            return failure == null;
        }
    }

    private final ParameterSpace space;
    private final List<Target> targets;
    private final Objective objective;
    private final RunLength length;

    public Evaluator(ParameterSpace space, List<Target> targets, Objective objective, RunLength length) {
        this.space = space;
        this.targets = List.copyOf(targets);
        this.objective = objective;
        this.length = length;
        this.targets.forEach(this::lengthFor);
    }

    public ParameterSpace space() {
        return space;
    }

    public List<Target> targets() {
        return targets;
    }

    public Objective objective() {
        return objective;
    }

    /** How long each evaluation's run is and what it leaves unmeasured. */
    public RunLength length() {
        return length;
    }

    public Evaluation evaluate(double[] point) {
        Map<String, Double> values = space.values(point);
        WormConfig cfg;
        try {
            cfg = space.config(point);
        } catch (ConfigException e) {
            return failed(point, values, "the model rejects the point: " + e.getMessage());
        }
        try {
            List<Map<Feature, double[]>> measured = measure(cfg);
            return new Evaluation(point.clone(), values, null, objective.score(targets, measured), measured);
        } catch (SimulationFailure e) {
            return failed(point, values, e.getMessage());
        } catch (ConfigException e) {
            return failed(point, values, "the model rejects the point's turn schedule: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            return failed(point, values, "the engine rejects the point: " + e.getMessage());
        }
    }

    /**
     * The simulated worm of {@code cfg} as each target sees it (same order).
     *
     * @param clips per target, the simulated worm's features: of the run recorded like it, or of
     *     its own replay for a path target
     * @param values per target, the features the objective compares
     */
    public record Measurement(List<ClipFeatures> clips, List<Map<Feature, double[]>> values) {
    }

    /** The simulated worm of {@code cfg} measured like each target (same order); throws on failure. */
    public List<Map<Feature, double[]>> measure(WormConfig cfg) {
        return measurement(cfg).values();
    }

    /** The simulated worm's features per target ({@link Measurement#clips}); throws on failure. */
    public List<ClipFeatures> clipFeatures(WormConfig cfg) {
        return measurement(cfg).clips();
    }

    /**
     * Measures {@code cfg} for every target: one run per distinct frame rate and medium of the clip
     * and literature targets (a target without frames is sampled like the first clip target), and for each path target the replay of
     * its postures ({@link ReplayRun#replay}); throws the {@link SimulationFailure} of a failed run.
     */
    public Measurement measurement(WormConfig cfg) {
        Map<String, MeasuredRun.Result> runs = new TreeMap<>();
        List<ClipFeatures> clips = new ArrayList<>();
        List<Map<Feature, double[]>> values = new ArrayList<>();
        Sampling shared = targets.stream().filter(t -> t.replay() == null).map(Target::sampling).filter(s -> !s.any())
                .findFirst().orElse(Sampling.ANY);
        for (Target t : targets) {
            if (t.replay() != null) {
                ReplayRun.Measured m = ReplayRun.replay(cfg, t.replay(), f -> { });
                if (!m.recording().complete()) {
                    throw m.recording().failure();
                }
                ClipFeatures cf = m.summary().features();
                Map<Feature, double[]> v = new EnumMap<>(Feature.class);
                if (cf != null) {
                    v.putAll(Measures.of(Measures.Summary.of(cf)));
                }
                v.put(Feature.PATH, new double[] {m.path().meanAlignedL()});
                clips.add(cf);
                values.add(v);
                continue;
            }
            if (t.turn() != null) {
                double fps = Math.min(t.sampling().fps(), 1 / cfg.numerics().stepS());
                TurnSchedule sc = t.turn();
                String key = fps + " turn " + sc;
                MeasuredRun.Result r = runs.computeIfAbsent(key, k -> MeasuredRun.run(sc.applyTo(cfg),
                        new MeasuredRun.Plan(sc.seconds(), TURN_WARMUP_S, fps, 0)));
                if (!r.complete()) {
                    throw r.recording().failure();
                }
                clips.add(r.features());
                Map<Feature, double[]> v = new EnumMap<>(Measures.of(Measures.Summary.of(r.features())));
                v.putAll(TurnTargets.measure(r.measured(), r.features()));
                values.add(v);
                continue;
            }
            Sampling s = t.sampling().any() ? shared : t.sampling();
            double fps = Math.min(s.fps(), 1 / cfg.numerics().stepS());
            WormConfig in = t.medium() == null ? cfg : cfg.withEnvironment(t.medium().applyTo(cfg.environment()));
            RunLength len = lengthFor(t);
            String key = fps + " " + t.medium() + " " + len.seconds() + " " + len.warmupS();
            MeasuredRun.Result r = runs.computeIfAbsent(key, k -> MeasuredRun.run(in,
                    new MeasuredRun.Plan(len.seconds(), len.warmupS(), fps, 0)));
            if (!r.complete()) {
                throw r.recording().failure();
            }
            ClipFeatures cf = features(r, s);
            clips.add(cf);
            values.add(Measures.of(Measures.Summary.of(cf)));
        }
        return new Measurement(clips, values);
    }

    /**
     * The run a target is compared with. A target in a medium of its own whose frequency goal f is
     * known gets at least {@value #WARMUP_PERIODS} periods 1/f of warm-up and {@value #MEASURED_PERIODS}
     * measured ones, so a slow gait in a viscous fluid is measured over as many undulations as a fast
     * one; every other target gets {@link #length()}.
     */
    public RunLength lengthFor(Target t) {
        Goal f = t.goals().get(Feature.FREQUENCY);
        if (t.medium() == null || f == null || !(f.values()[0] > 0)) {
            return length;
        }
        double period = 1 / f.values()[0];
        double warm = Math.max(length.warmupS(), WARMUP_PERIODS * period);
        double seconds = Math.max(length.seconds(), warm + MEASURED_PERIODS * period);
        if (seconds > MAX_RUN_S) {
            throw new org.wormsim.base.InputException(String.format(java.util.Locale.ROOT, "target %s: its frequency goal"
                    + " of %.3g Hz would need runs of %.0f s, more than %d", t.name(), f.values()[0], seconds, MAX_RUN_S));
        }
        return new RunLength(seconds, warm);
    }

    /** Features of a run's measured frames, cut into the target's segmentation first if it is uniform. */
    static ClipFeatures features(MeasuredRun.Result r, Sampling s) {
        if (s.uniformPieces() == 0) {
            return r.features();
        }
        Segmentation seg = Segmentation.uniform(s.uniformPieces());
        List<SkeletonFrame> cut = new ArrayList<>();
        for (SkeletonFrame f : r.measured().frames()) {
            cut.add(f.hasLine() ? new SkeletonFrame(f.index(), f.timeS(), f.status(), seg.cut(f.spine())) : f);
        }
        SkeletonSeries m = r.measured();
        return FeatureExtractor.extract(new SkeletonSeries(LengthUnit.UM, seg.points(), m.fps(), "uniform",
                m.provenance(), cut));
    }

    private static Evaluation failed(double[] point, Map<String, Double> values, String why) {
        return new Evaluation(point.clone(), values, why, Objective.Score.failed(), List.of());
    }

}
