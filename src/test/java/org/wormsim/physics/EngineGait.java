package org.wormsim.physics;

import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.Posture;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * One engine run under the CPG as the physics tests and probes read it: {@link MeasuredRun} at
 * {@value #FPS} frames per simulated second, so every gait figure (forward speed, amplitude,
 * frequency, wavelength, mean |bend| per joint) is the one {@code FeatureExtractor} gives
 * (docs/FEATURES.md). What is not a gait feature (cost, heading change) is derived here from the
 * run's frames and times.
 *
 * @param run what {@link MeasuredRun} gave
 * @param seconds simulated duration of the run, s
 */
public record EngineGait(MeasuredRun.Result run, double seconds) {
    /** Frames per simulated second (a frame every 50 ms). */
    static final double FPS = 20;

    /** Runs {@code config} on the engine {@code engine} builds, measuring the frames from {@code warmupS} on. */
    public static EngineGait of(WormConfig config, Function<WormConfig, WormPhysics> engine, double seconds,
            double warmupS) {
        return new EngineGait(MeasuredRun.run(config, engine, new MeasuredRun.Plan(seconds, warmupS, FPS, 0)),
                seconds);
    }

    /** The features of the measured frames; throws the run's failure when it stopped early. */
    public ClipFeatures features() {
        if (!run.complete()) {
            throw run.recording().failure();
        }
        return run.features();
    }

    /** Mean |bend| of joints J1 … J(N−1), index 0 = J1, rad. */
    public double[] meanAbsBendRad() {
        ClipFeatures f = features();
        double[] b = new double[f.jointCount()];
        for (int j = 1; j <= b.length; j++) {
            b[j - 1] = f.meanAbsBendRad(j);
        }
        return b;
    }

    /** Simulated seconds per second of thread CPU (controller, physics, frames). */
    public double cpuRealTimeFactor() {
        return seconds / run.cpuS();
    }

    /**
     * Turn of the head direction (the principal axis oriented toward the head, as the feature
     * extractor defines it) from the first to the last measured frame, counter-clockwise &gt; 0, rad.
     */
    public double headingChangeRad() {
        List<SkeletonFrame> f = run.measured().frames();
        Posture a = Posture.of(f.get(0).spine());
        Posture b = Posture.of(f.get(f.size() - 1).spine());
        return Math.atan2(a.ux() * b.uy() - a.uy() * b.ux(), a.ux() * b.ux() + a.uy() * b.uy());
    }

    /** One line of gait figures and cost, then the mean |bend| per joint. */
    public String summary() {
        ClipFeatures f = features();
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "speed %.2f um/s  amplitude %.2f %%  freq %.3f Hz  wavelength %.3f L  %.3gx real time "
                        + "(%.1f s in %.2f s wall, %.2f s thread CPU)%n  mean|bend|:",
                f.meanForwardSpeedUmPerS(), f.amplitudePercent(), f.frequencyHz(), f.wavelengthBodyLengths(),
                cpuRealTimeFactor(), seconds, run.wallS(), run.cpuS()));
        for (double x : meanAbsBendRad()) {
            b.append(String.format(Locale.ROOT, " %.4f", x));
        }
        return b.toString();
    }
}
