package org.wormsim.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;
import java.util.function.UnaryOperator;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.LocalThreshold;
import org.wormsim.analyzer.Polarity;
import org.wormsim.analyzer.StageMode;
import org.wormsim.analyzer.Switch;
import org.wormsim.analyzer.ThresholdMethod;
import org.wormsim.base.ConfigException;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Roi;
import picocli.CommandLine.Option;

/**
 * The analyzer settings options {@code analyze} and {@code bench analyze} share: the embedded
 * defaults ({@code resources/analyzer.json}), then {@code --config}, then each {@code --set}, then
 * the explicit options as typed overrides, which therefore win.
 */
final class AnalyzerOptions {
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
            description = "Measure the camera's motion and record plate positions, for skeletons and features on the plate:"
            + " on (alone: on), off, or auto (default: measured when the background moves in the first 2 s).")
    private StageMode stageMotion;

    @Option(names = "--coils", paramLabel = "on|off", description = "Fit a pose to coiled, self-touching frames (default on).")
    private Switch coils;

    @Option(names = "--worms", paramLabel = "all|1|N", description = "Worms followed: all (default; each with an"
            + " identity, a centre-line file and a WCON record), 1 (the largest region of each frame), or the N longest tracks.")
    private String worms;

    @Option(names = "--min-track-s", paramLabel = "S", description = "Leave out tracks seen for less than S seconds (default 1).")
    private Double minTrackS;

    @Option(names = "--threshold", paramLabel = "METHOD", description = "local (3x3 rule, default) or adaptive (OpenCV).")
    private ThresholdMethod threshold;

    @Option(names = "--dark-sigmas", paramLabel = "K", description = "Local rule: noise sigmas below background for worm.")
    private Double darkSigmas;

    @Option(names = "--edge-sigmas", paramLabel = "K", description = "Local rule: 3x3 std, in noise sigmas, marking an edge.")
    private Double edgeSigmas;

    @Option(names = "--block-size", paramLabel = "N", description = "Adaptive: odd block side, px.")
    private Integer blockSize;

    @Option(names = "--block-offset", paramLabel = "C", description = "Adaptive: gray levels below the block mean.")
    private Double blockOffset;

    @Option(names = "--config", paramLabel = "FILE", description = "JSON file with any subset of the settings.")
    private Path config;

    @Option(names = "--set", paramLabel = "key=value", description = "Override one setting, e.g. threshold.local.darkSigmas=4.")
    private List<String> sets = new ArrayList<>();

    /** The resolved settings; an error names the key or the option. */
    AnalyzerConfig settings() {
        AnalyzerConfig c = AnalyzerConfig.loader().load(config, sets);
        AnalyzerConfig.Input in = c.input();
        if (roi != null) {
            in = in.withRoi(parsed("--roi", roi, Roi::parse));
        }
        if (frames != null) {
            in = in.withFrames(parsed("--frames", frames, FrameRange::parse));
        }
        if (fps != null) {
            in = in.withFps(positive("--fps", fps));
        }
        if (umPerPx != null) {
            in = in.withUmPerPx(positive("--um-per-px", umPerPx));
        }
        AnalyzerConfig.Threshold t = c.threshold();
        if (invert) {
            t = t.withPolarity(Polarity.LIGHT);
        }
        if (threshold != null) {
            t = t.withMethod(threshold);
        }
        LocalThreshold.Settings local = t.local();
        if (darkSigmas != null) {
            local = option("--dark-sigmas", local, l -> l.withDarkSigmas(darkSigmas));
        }
        if (edgeSigmas != null) {
            local = option("--edge-sigmas", local, l -> l.withEdgeSigmas(edgeSigmas));
        }
        AnalyzerConfig.Adaptive adaptive = t.adaptive();
        if (blockSize != null) {
            adaptive = option("--block-size", adaptive, a -> a.withBlockSize(blockSize));
        }
        if (blockOffset != null) {
            adaptive = option("--block-offset", adaptive, a -> a.withOffset(blockOffset));
        }
        t = t.withLocal(local).withAdaptive(adaptive);
        c = c.withInput(in).withThreshold(t).withCoils(c.coils().withEnabled(coils == null ? c.coils().enabled() : coils == Switch.ON));
        AnalyzerConfig.Plate plate = c.plate();
        if (worms != null) {
            plate = option("--worms", plate, p -> p.withWorms(worms));
        }
        if (minTrackS != null) {
            plate = option("--min-track-s", plate, p -> p.withMinTrackS(minTrackS));
        }
        c = c.withPlate(plate);
        return stageMotion == null ? c : c.withStage(c.stage().withMode(stageMotion));
    }

    /** {@code settings} changed by {@code change}; a rejected value is reported under {@code option}. */
    private static <T> T option(String option, T settings, UnaryOperator<T> change) {
        try {
            return change.apply(settings);
        } catch (ConfigException e) {
            throw new ConfigException(option, e.problem());
        }
    }

    private static <T> T parsed(String option, String text, Function<String, T> parser) {
        try {
            return parser.apply(text);
        } catch (IllegalArgumentException e) {
            throw new ConfigException(option, e.getMessage());
        }
    }

    private static double positive(String option, double v) {
        if (!(v > 0) || Double.isInfinite(v)) {
            throw new ConfigException(option, "must be > 0, got " + v);
        }
        return v;
    }
}
