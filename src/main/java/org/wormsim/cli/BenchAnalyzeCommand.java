package org.wormsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.io.ConfigLoader;
import org.wormsim.skeleton.BodyFrame;
import org.wormsim.video.FrameSource;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim bench analyze CLIP}: frames/s of decoding alone, then of the whole pipeline
 * (decode thread + analysis thread, no files written), on the same clip in one run.
 */
@Command(name = "analyze", mixinStandardHelpOptions = true,
        description = "Benchmark the analyzer: decode-only and whole-pipeline frames/s on one clip.")
public final class BenchAnalyzeCommand implements Callable<Integer> {
    @Parameters(paramLabel = "CLIP", description = "A video file or image folder.")
    private Path clip;

    @Option(names = "--roi", paramLabel = "x,y,w,h", description = "Region of interest, pixels.")
    private String roi;

    @Option(names = "--fps", paramLabel = "F", description = "Frame rate (needed for image folders).")
    private Double fps;

    @Option(names = "--set", paramLabel = "key=value", description = "Override one analyzer setting.")
    private List<String> sets = new ArrayList<>();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        List<String> s = new ArrayList<>(sets);
        if (roi != null) {
            AnalyzerConfig.parseRoi("--roi", roi);
            s.add("input.roi=\"" + roi + "\"");
        }
        if (fps != null) {
            s.add("input.fps=" + fps);
        }
        AnalyzerConfig cfg = ConfigLoader.analyzer().load(null, s);
        double f = cfg.input().fps() > 0 ? cfg.input().fps() : Double.NaN;
        int[] range = cfg.input().frameRange();
        PrintWriter out = spec.commandLine().getOut();
        long t0 = System.nanoTime();
        int decoded = 0;
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1])) {
            while (src.next() != null) {
                decoded++;
            }
        }
        double decodeS = (System.nanoTime() - t0) / 1e9;
        long t1 = System.nanoTime();
        List<BodyFrame> frames;
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1])) {
            FrameAnalyzer a = new FrameAnalyzer(cfg, AnalyzeClip.thresholder(cfg), src.roi());
            frames = AnalyzeRunner.run(src, a, (fr, an) -> { }, new AnalyzeProgress(out, false));
        }
        double allS = (System.nanoTime() - t1) / 1e9;
        long ok = frames.stream().filter(BodyFrame::ok).count();
        double dFps = decoded / decodeS;
        double pFps = frames.size() / allS;
        out.println("clip: " + clip + (roi == null ? "" : " (ROI " + roi + ")") + ", threshold " + cfg.threshold().method()
                + ", " + Runtime.getRuntime().availableProcessors() + " cores");
        out.println(String.format(Locale.ROOT, "decode only:    %d frames in %.2f s = %.0f frames/s", decoded, decodeS, dFps));
        out.println(String.format(Locale.ROOT, "whole pipeline: %d frames in %.2f s = %.0f frames/s (%.0f%% of decode-only; %d ok)",
                frames.size(), allS, pFps, 100 * pFps / dFps, ok));
        out.flush();
        return 0;
    }
}
