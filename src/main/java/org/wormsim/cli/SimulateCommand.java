package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.Callable;
import org.wormsim.control.Controller;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.Recording;
import org.wormsim.sim.RunOutput;
import org.wormsim.sim.RunSummary;
import org.wormsim.sim.Simulation;
import org.wormsim.sim.SkeletonRecorder;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim simulate}: runs the worm headless and writes its skeletons, WCON and summary. */
@Command(name = "simulate", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run the simulator headless on the embedded defaults (or a config) and write skeletons.")
public final class SimulateCommand implements Callable<Integer> {
    /** Longest run accepted, simulated seconds (one day). */
    static final double MAX_SECONDS = 86_400;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "30", description = "Simulated duration, s (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--fps", defaultValue = "25", description = "Skeleton frames per simulated second (default ${DEFAULT-VALUE}).")
    private double fps;

    @Option(names = "--out", required = true, description = "Output folder.")
    private Path out;

    @Option(names = "--force", description = "Write into a non-empty --out, replacing its files.")
    private boolean force;

    @Option(names = "--seed", description = "Start the CPG at a random head phase drawn from this seed (default: phase 0).")
    private Long seed;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Option(names = "--quiet", description = "Print no summary.")
    private boolean quiet;

    @Option(names = "--wcon-zip", description = "Write the WCON output zipped (NAME.wcon.zip), for large outputs.")
    private boolean wconZip;

    @Override
    public Integer call() throws IOException {
        WormConfig cfg = model.load();
        validate(cfg);
        RunOutput output = RunOutput.prepare(out, force);
        Map<String, Object> options = new LinkedHashMap<>();
        options.put("seconds", seconds);
        options.put("fps", fps);
        options.put("seed", seed == null ? "none" : seed);
        options.put("engine", cfg.numerics().engine().name());
        double phase = seed == null ? 0.0 : 2 * Math.PI * new Random(seed).nextDouble();
        PrintWriter err = spec.commandLine().getErr();
        Recording rec;
        try (Simulation sim = new Simulation(Engines.create(cfg), Controller.of(cfg, phase), cfg.numerics());
             ProgressBar bar = ProgressBar.onTerminal(err, "simulate")) {
            rec = new SkeletonRecorder(seconds, fps).run(sim, seconds > 3 ? bar : f -> { });
        }
        RunSummary summary = RunSummary.of(cfg, rec, fps);
        output.write(cfg, options, rec, fps, summary, wconZip);
        PrintWriter o = spec.commandLine().getOut();
        if (!quiet) {
            o.print(summary.text(out));
            o.flush();
        }
        if (rec.tooManyUnconverged()) {
            err.println(String.format(java.util.Locale.ROOT, "wormsim: %d of %d steps (%.1f %%, more than the %.0f %% a"
                    + " converged run allows) did not converge and were redone as smaller steps, the first at t = %.4f s;"
                    + " lower numerics.stepMs (run.json: solver)", rec.unconvergedSteps(), rec.physicsSteps(),
                    100.0 * rec.unconvergedSteps() / rec.physicsSteps(), 100 * Recording.MAX_UNCONVERGED_FRACTION,
                    rec.firstUnconvergedTimeS()));
            err.flush();
            return 1;
        }
        if (rec.unconvergedSteps() > 0) {
            err.println(String.format(java.util.Locale.ROOT, "wormsim: warning: %d of %d step solves did not converge"
                    + " and were redone as smaller steps, the first at t = %.4f s (run.json: solver)",
                    rec.unconvergedSteps(), rec.physicsSteps(), rec.firstUnconvergedTimeS()));
            err.flush();
        }
        if (!rec.complete()) {
            err.println("wormsim: " + rec.failure().getMessage() + "; the " + rec.frames().size()
                    + " frames before it are in " + out);
            err.flush();
            return 1;
        }
        return 0;
    }

    private void validate(WormConfig cfg) {
        if (!(seconds > 0) || seconds > MAX_SECONDS) {
            throw new InputException("--seconds: must be > 0 and <= " + (long) MAX_SECONDS + ", got " + seconds);
        }
        double maxFps = 1.0 / cfg.numerics().stepS();
        if (!(fps > 0) || fps > maxFps) {
            throw new InputException("--fps: must be > 0 and <= " + maxFps + " (one frame per physics step), got " + fps);
        }
    }
}
