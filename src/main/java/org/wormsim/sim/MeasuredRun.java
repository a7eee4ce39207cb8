package org.wormsim.sim;

import java.util.List;
import java.util.Map;
import java.util.function.Function;
import org.wormsim.base.CpuClock;
import org.wormsim.control.Controller;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.WormPhysics;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Runs a worm headless under its controller and measures it the way a filmed worm is measured: the
 * skeletons recorded at a fixed frame rate ({@link SkeletonRecorder}) after a warm-up go through
 * {@link FeatureExtractor}, the one implementation of every feature. Used by the fit, the
 * experiments and the tests, so that every figure of a gait comes from the same code.
 */
public final class MeasuredRun {
    /** Segmentation label of simulated skeletons: the joints sit at the body's (Table 1) proportions. */
    public static final String SEGMENTATION = "simulated joints";

    /**
     * What a run gave.
     *
     * @param recording every frame from t = 0, and the failure if the run stopped early
     * @param measured the frames at or after the warm-up, as a skeleton series in µm
     * @param features features of {@code measured}; null when the run failed or fewer than two
     *     frames were measured
     * @param wallS wall time of the physics and controller, s
     * @param cpuS thread CPU time of the physics and controller, s
     */
    public record Result(Recording recording, SkeletonSeries measured, ClipFeatures features, double wallS,
            double cpuS) {
        public boolean complete() {
            return recording.complete();
        }
    }

    /**
     * What to run.
     *
     * @param seconds simulated duration, s &gt; 0
     * @param warmupS frames before this time are not measured, s in [0, seconds)
     * @param fps frames per simulated second, &gt; 0
     * @param phaseRad CPG head phase at the start, rad
     */
    public record Plan(double seconds, double warmupS, double fps, double phaseRad) {
        public Plan {
            if (!(seconds > 0) || !(warmupS >= 0) || !(warmupS < seconds) || !(fps > 0)
                    || !Double.isFinite(seconds + warmupS + fps + phaseRad)) {
                throw new IllegalArgumentException("need seconds > warmupS >= 0 and fps > 0, got " + seconds + ", "
                        + warmupS + ", " + fps);
            }
        }
    }

    private MeasuredRun() {
    }

    /** Runs {@code config} on the engine it names. */
    public static Result run(WormConfig config, Plan plan) {
        return run(config, Engines::create, plan);
    }

    /** Runs {@code config} on the engine {@code engine} builds (tests compare engine variants). */
    public static Result run(WormConfig config, Function<WormConfig, WormPhysics> engine, Plan plan) {
        long cpu0 = CpuClock.threadNs();
        long wall0 = System.nanoTime();
        Recording rec;
        try (Simulation sim = new Simulation(engine.apply(config), Controller.of(config, plan.phaseRad()),
                config.numerics())) {
            rec = new SkeletonRecorder(plan.seconds(), plan.fps()).run(sim, f -> { });
        }
        double wallS = (System.nanoTime() - wall0) / 1e9;
        double cpuS = (CpuClock.threadNs() - cpu0) / 1e9;
        List<SkeletonFrame> kept = rec.frames().stream()
                .filter(f -> f.timeS() >= plan.warmupS() - 1e-9).toList();
        SkeletonSeries measured = new SkeletonSeries(LengthUnit.UM, config.body().segmentCount() + 1, plan.fps(),
                SEGMENTATION, Map.of(), kept);
        ClipFeatures features = rec.complete() && kept.size() >= 2 ? FeatureExtractor.extract(measured) : null;
        return new Result(rec, measured, features, wallS, cpuS);
    }
}
