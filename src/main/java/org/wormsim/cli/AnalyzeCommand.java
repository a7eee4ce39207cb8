package org.wormsim.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.batch.BatchRunner;
import org.wormsim.batch.BatchSummary;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.base.ConfigException;
import org.wormsim.sim.ProgressListener;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim analyze INPUT... --out DIR}: video files or image folders to body files, WCON and
 * optional overlays (docs/ANALYZER.md). Settings: {@code resources/analyzer.json}, then {@code --config},
 * then {@code --set}, then the explicit options. One input that fails exits 2 with one line; in
 * a batch each failure is reported, the others still run, and the exit code is 1.
 */
@Command(name = "analyze", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Turn worm videos or image folders into body files (centre-line pixel paths).")
public final class AnalyzeCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "INPUT", description = "Video files or folders of PNG/JPEG/TIFF images.")
    private List<Path> inputs;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    private Path out;

    @Option(names = "--roi", paramLabel = "x,y,w,h", description = "Analyse only this region (pixels).")
    private String roi;

    @Option(names = "--frames", paramLabel = "from:to", description = "Frame range, inclusive; either side may be empty.")
    private String frames;

    @Option(names = "--fps", paramLabel = "F", description = "Frame rate (required for image folders; overrides the container's).")
    private Double fps;

    @Option(names = "--um-per-px", paramLabel = "S", description = "Pixel size in µm; without it outputs stay in pixels.")
    private Double umPerPx;

    @Option(names = "--invert", description = "Light worm on a dark field (default: decided on the first frame).")
    private boolean invert;

    @Option(names = "--stage-motion", arity = "0..1", fallbackValue = "on", paramLabel = "off|on|auto",
            description = "Measure the background's (camera's) motion and record plate positions, so skeletons and"
            + " features are in plate coordinates: on (alone: on), off, or auto (default: measured when the"
            + " background moves in the first 2 s, and the summary says so).")
    private String stageMotion;

    @Option(names = "--threshold", paramLabel = "METHOD", description = "local (3x3 rule, default) or adaptive (OpenCV).")
    private String threshold;

    @Option(names = "--dark-sigmas", paramLabel = "K", description = "Local rule: noise sigmas below background for worm.")
    private Double darkSigmas;

    @Option(names = "--edge-sigmas", paramLabel = "K", description = "Local rule: 3x3 std, in noise sigmas, marking an edge.")
    private Double edgeSigmas;

    @Option(names = "--block-size", paramLabel = "N", description = "Adaptive: odd block side, px.")
    private Integer blockSize;

    @Option(names = "--block-offset", paramLabel = "C", description = "Adaptive: gray levels below the block mean.")
    private Double blockOffset;

    @Option(names = "--overlay", description = "Also write the frames with mask outline, centre line and ends drawn.")
    private boolean overlay;

    @Option(names = "--wcon-zip", description = "Write the WCON output zipped (NAME.wcon.zip), for large outputs.")
    private boolean wconZip;

    @Option(names = "--force", description = "Redo clips whose outputs are up to date.")
    private boolean force;

    @Option(names = "--config", paramLabel = "FILE", description = "JSON file with any subset of the settings.")
    private Path config;

    @Option(names = "--set", paramLabel = "key=value", description = "Override one setting, e.g. threshold.local.darkSigmas=4.")
    private List<String> sets = new ArrayList<>();

    @CommandLine.Mixin
    private SlurmCliOptions slurm = new SlurmCliOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        AnalyzerConfig cfg = AnalyzerConfig.loader().load(config, allSets());
        String settings = Json.mapper().writer().without(SerializationFeature.INDENT_OUTPUT).writeValueAsString(cfg);
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter stderr = spec.commandLine().getErr();
        Map<String, Path> names = new HashMap<>();
        for (Path in : inputs) {
            Path prev = names.put(AnalyzeClip.baseName(in), in);
            if (prev != null && !prev.toAbsolutePath().normalize().equals(in.toAbsolutePath().normalize())) {
                throw new InputException(in + ": its outputs would overwrite those of " + prev + " (same name)");
            }
        }
        if (slurm.slurm) {
            return submitToSlurm(stdout);
        }
        AnalyzeProgress progress = new AnalyzeProgress(stderr, System.console() != null);
        AnalyzeClip clip = new AnalyzeClip(cfg, settings, overlay, wconZip, progress);
        if (java.nio.file.Files.exists(out) && !java.nio.file.Files.isDirectory(out)) {
            throw new InputException(out + ": --out must be a folder, this is a file");
        }
        List<AnalyzeClip.Item> items = new ArrayList<>();
        for (Path in : inputs) {
            items.add(clip.item(in, out));
        }
        BatchRunner runner = new BatchRunner(stdout, stderr, ProgressListener.NONE);
        BatchRunner.Mode mode = force ? BatchRunner.Mode.FORCE : BatchRunner.Mode.SKIP_DONE;
        if (items.size() == 1) {
            try {
                runner.runSingle(items.get(0), mode);
            } catch (java.io.IOException e) {
                throw new InputException(inputs.get(0) + ": cannot write outputs to " + out + ": " + e.getMessage(), e);
            }
            return 0;
        }
        BatchSummary summary = runner.run(items, mode, 1);
        summary.print(stdout, "clips");
        return summary.exitCode();
    }

    /** One item per clip, each {@code analyze CLIP --out DIR} with the options given, as one SLURM array. */
    private int submitToSlurm(PrintWriter stdout) throws java.io.IOException {
        java.util.Set<String> ids = SlurmSubmission.ids();
        List<org.wormsim.batch.BatchPlan.PlanItem> items = new ArrayList<>();
        for (Path in : inputs) {
            List<String> args = new ArrayList<>(List.of("analyze", in.toString(), "--out", out.toString()));
            args.addAll(CommandArgs.given(spec, CommandArgs.BATCH));
            if (force) {
                args.add("--force");
            }
            items.add(new org.wormsim.batch.BatchPlan.PlanItem(SlurmSubmission.itemId(AnalyzeClip.baseName(in), ids), args, ""));
        }
        return SlurmSubmission.submit(out, "analyze", items, org.wormsim.batch.BatchFolder.Start.FORCE, slurm, stdout);
    }

    /** The user's --set list followed by the explicit options, which therefore win. */
    private List<String> allSets() throws JsonProcessingException {
        List<String> s = new ArrayList<>(sets);
        if (roi != null) {
            AnalyzerConfig.parseRoi("--roi", roi);
            s.add("input.roi=" + quote(roi));
        }
        if (frames != null) {
            AnalyzerConfig.parseFrames("--frames", frames);
            s.add("input.frames=" + quote(frames));
        }
        if (fps != null) {
            if (!(fps > 0) || fps.isInfinite()) {
                throw new ConfigException("--fps", "must be > 0, got " + fps);
            }
            s.add("input.fps=" + fps);
        }
        if (umPerPx != null) {
            if (!(umPerPx > 0) || umPerPx.isInfinite()) {
                throw new ConfigException("--um-per-px", "must be > 0, got " + umPerPx);
            }
            s.add("input.umPerPx=" + umPerPx);
        }
        if (stageMotion != null) {
            s.add("stage.mode=" + quote(stageMotion));
        }
        if (invert) {
            s.add("threshold.polarity=\"light\"");
        }
        if (threshold != null) {
            s.add("threshold.method=" + quote(threshold));
        }
        add(s, "threshold.local.darkSigmas", darkSigmas);
        add(s, "threshold.local.edgeSigmas", edgeSigmas);
        add(s, "threshold.adaptive.blockSize", blockSize);
        add(s, "threshold.adaptive.offset", blockOffset);
        return s;
    }

    private static void add(List<String> s, String key, Number v) {
        if (v != null) {
            s.add(key + "=" + v);
        }
    }

    private static String quote(String v) throws JsonProcessingException {
        return Json.mapper().writeValueAsString(v);
    }
}
