package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.base.ExitCode;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.replay.ReplayInput;
import org.wormsim.replay.ReplayRun;
import org.wormsim.sim.HeadlessRun;
import org.wormsim.sim.Recording;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim simulate}: runs the worm headless and writes its skeletons, WCON and summary ({@link HeadlessRun}). */
@Command(name = "simulate", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run the simulator headless on the embedded defaults (or a config) and write skeletons.")
public final class SimulateCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "30", description = "Simulated duration, s (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--fps", defaultValue = "25", description = "Skeleton frames per simulated second (default ${DEFAULT-VALUE}).")
    private double fps;

    @Option(names = "--out", required = true, description = "Output folder.")
    private Path out;

    @Option(names = "--force", description = "Replace the folder an earlier run wrote at --out, once this one is complete.")
    private boolean force;

    @Option(names = "--seed", description = "Start the CPG at a random head phase drawn from this seed (default: phase 0).")
    private Long seed;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Option(names = "--quiet", description = "Print no summary.")
    private boolean quiet;

    @Option(names = "--wcon-zip", description = "Write the WCON output zipped (NAME.wcon.zip), for large outputs.")
    private boolean wconZip;

    @Option(names = "--replay", description = "Drive the joints with a measured worm's bends (skeleton file, WCON or kymogram"
            + " CSV) instead of the controller; the medium decides where it goes. The file sets duration and frame rate"
            + " (no --seconds, --fps or --seed).")
    private Path replay;

    @Option(names = "--replay-fps", description = "Frame rate of the --replay file, frames/s (default: the file's; a kymogram has none).")
    private Double replayFps;

    @Option(names = "--replay-id", paramLabel = "ID", description = "The worm of a --replay WCON that holds several.")
    private String replayId;

    @Override
    public Integer call() throws IOException {
        PrintWriter err = spec.commandLine().getErr();
        WormConfig config = model.load();
        Recording rec;
        String text;
        try (ProgressBar bar = ProgressBar.onTerminal(err, replay == null ? "simulate" : "replay")) {
            if (replay != null) {
                for (String o : List.of("--seconds", "--fps", "--seed")) {
                    if (spec.commandLine().getParseResult().hasMatchedOption(o)) {
                        throw new InputException(o + ": a --replay runs as long and records as often as its file");
                    }
                }
                ReplayInput in = ReplayInput.read(replay, replayFps == null ? Double.NaN : replayFps, replayId);
                ReplayRun.Outcome r = ReplayRun.run(config, in, out, force, wconZip, in.durationS() > 3 ? bar : f -> { });
                rec = r.recording();
                text = r.text();
            } else {
                HeadlessRun.Outcome r = HeadlessRun.run(config, seconds, fps, seed, out, force, wconZip, seconds > 3 ? bar : f -> { });
                rec = r.recording();
                text = r.summary().text(out);
            }
        }
        if (!quiet) {
            spec.commandLine().getOut().print(text);
            spec.commandLine().getOut().flush();
        }
        String solver = rec.solverNote();
        if (solver != null) {
            err.println("wormsim: " + solver);
            err.flush();
            if (rec.tooManyUnconverged()) {
                return ExitCode.PARTIAL.code();
            }
        }
        if (!rec.complete()) {
            err.println("wormsim: " + rec.failure().getMessage() + "; the " + rec.frames().size()
                    + " frames before it are in " + out);
            err.flush();
            return ExitCode.PARTIAL.code();
        }
        return 0;
    }
}
