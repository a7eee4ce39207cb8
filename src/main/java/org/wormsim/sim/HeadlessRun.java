package org.wormsim.sim;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Random;
import org.wormsim.base.InputException;
import org.wormsim.base.OutputFolder;
import org.wormsim.control.Controller;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.SimulationFailure;

/**
 * A headless run into its output folder, as {@code wormsim simulate} makes it: the worm simulated
 * for a duration, its skeleton recorded at a frame rate ({@link SkeletonRecorder}), measured
 * ({@link RunSummary}) and written with the resolved config and the run's options ({@link RunOutput}).
 * With a seed the CPG starts at a random head phase drawn from it, else at phase 0.
 */
public final class HeadlessRun {
    /** Longest run accepted, simulated seconds (one day). */
    public static final double MAX_SECONDS = 86_400;

    /**
     * Least bend, rad, that some joint of a run at least one CPG period long (λ·Δt_cpg, the time a
     * body wave takes to pass every joint) must reach for the run to count as locomotion: half a
     * degree, below what a tracker resolves on a 1 mm worm (a 45 µm segment bent 0.5° moves its end 0.4 µm).
     */
    public static final double MIN_BEND_RAD = Math.toRadians(0.5);

    /** What the run recorded and what it measured. */
    public record Outcome(Recording recording, RunSummary summary) {
    }

    private HeadlessRun() {
    }

    /**
     * Runs {@code config} for {@code seconds} at {@code fps} frames per simulated second and writes it
     * into {@code out} as a transaction ({@link OutputFolder}): the folder appears, or replaces the old
     * one ({@code force}), only when all its files are written.
     *
     * @param seed the seed of the starting phase, or null for phase 0
     */
    public static Outcome run(WormConfig config, double seconds, double fps, Long seed, Path out, boolean force,
            boolean wconZip, ProgressListener progress) throws IOException {
        if (!(seconds > 0) || seconds > MAX_SECONDS) {
            throw new InputException("--seconds: must be > 0 and <= " + (long) MAX_SECONDS + ", got " + seconds);
        }
        double maxFps = 1.0 / config.numerics().stepS();
        if (!(fps > 0) || fps > maxFps) {
            throw new InputException("--fps: must be > 0 and <= " + maxFps + " (one frame per physics step), got " + fps);
        }
        SkeletonRecorder recorder = new SkeletonRecorder(seconds, fps);
        int frames = recorder.frameCount();
        if (frames < 2) {
            throw new InputException("--fps " + fps + " over --seconds " + seconds + ": records " + frames
                    + " frame, and a run's features need at least 2 (raise --fps or --seconds)");
        }
        try (OutputFolder folder = OutputFolder.begin("--out", out, force, RunOutput.RUN)) {
            RunOutput output = RunOutput.in(folder.dir());
            Map<String, Object> options = new LinkedHashMap<>();
            options.put("seconds", seconds);
            options.put("fps", fps);
            options.put("seed", seed == null ? "none" : seed);
            options.put("engine", config.numerics().engine().name());
            double phase = seed == null ? 0.0 : 2 * Math.PI * new Random(seed).nextDouble();
            Recording rec;
            try (Simulation sim = new Simulation(Engines.create(config), Controller.of(config, phase), config.numerics())) {
                rec = recorder.run(sim, progress);
            }
            double periodS = config.cpg().wavelengthJoints() * config.cpg().intervalMs() / 1000;
            if (rec.complete() && seconds >= periodS && rec.largestBendRad() < MIN_BEND_RAD) {
                rec = rec.failedWith(new SimulationFailure(seconds, String.format(java.util.Locale.ROOT,
                        "the body never bent more than %.2g° at any joint (a moving worm bends %.1f° or more):"
                        + " these settings move nothing", Math.toDegrees(rec.largestBendRad()), Math.toDegrees(MIN_BEND_RAD))));
            }
            RunSummary summary = RunSummary.of(config, rec, fps);
            output.write(config, options, rec, fps, summary, wconZip);
            folder.commit();
            return new Outcome(rec, summary);
        }
    }
}
