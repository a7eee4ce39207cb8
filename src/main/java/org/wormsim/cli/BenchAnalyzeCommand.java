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
 * (decode thread + analysis thread, no files written) twice, on the same clip in one run: "cold"
 * includes the JIT compiling the analyzer (what a single-clip {@code analyze} pays), "warm" is the
 * steady state later clips of a batch run at. Timing starts
 * once the source is open (native libraries loaded); the JIT warms up within the run. CPU time is
 * the whole process's, so it shows the cost per frame whatever else loads the machine.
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

    /** One timed run of the whole pipeline. */
    private record Pass(int frames, long ok, double wallS, double cpuS) {
    }

    private Pass pipeline(AnalyzerConfig cfg, double f, int[] range, PrintWriter out) throws java.io.IOException {
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1])) {
            FrameAnalyzer a = new FrameAnalyzer(cfg, AnalyzeClip.thresholder(cfg), src.roi());
            long t = System.nanoTime();
            long c = cpuNs();
            List<BodyFrame> frames = AnalyzeRunner.run(src, a, (fr, an) -> { }, new AnalyzeProgress(out, false));
            return new Pass(frames.size(), frames.stream().filter(BodyFrame::ok).count(), (System.nanoTime() - t) / 1e9,
                    (cpuNs() - c) / 1e9);
        }
    }

    private static void print(PrintWriter out, String label, Pass p, double decodeFps) {
        double fps = p.frames() / p.wallS();
        out.println(String.format(Locale.ROOT, "%s %d frames in %.2f s = %.0f frames/s (%.0f%% of decode-only; CPU %.2f ms/frame; %d ok)",
                label, p.frames(), p.wallS(), fps, 100 * fps / decodeFps, 1000 * p.cpuS() / Math.max(1, p.frames()), p.ok()));
    }

    /** CPU time of the whole process (all threads, native decoder threads too), ns; 0 when unavailable. */
    private static long cpuNs() {
        java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean sun ? sun.getProcessCpuTime() : 0;
    }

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
        int decoded = 0;
        long t0;
        long c0;
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1])) {
            t0 = System.nanoTime();
            c0 = cpuNs();
            while (src.next() != null) {
                decoded++;
            }
        }
        double decodeS = (System.nanoTime() - t0) / 1e9;
        double decodeCpu = (cpuNs() - c0) / 1e9;
        Pass cold = pipeline(cfg, f, range, out);
        Pass warm = pipeline(cfg, f, range, out);
        double dFps = decoded / decodeS;
        int cores = Runtime.getRuntime().availableProcessors();
        out.println("clip: " + clip + (roi == null ? "" : " (ROI " + roi + ")") + ", threshold " + cfg.threshold().method()
                + ", " + cores + " cores, load average " + String.format(Locale.ROOT, "%.1f",
                        java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage()));
        out.println(String.format(Locale.ROOT, "decode only:           %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame)",
                decoded, decodeS, dFps, 1000 * decodeCpu / Math.max(1, decoded)));
        print(out, "whole pipeline, cold:", cold, dFps);
        print(out, "whole pipeline, warm:", warm, dFps);
        out.flush();
        return 0;
    }
}
