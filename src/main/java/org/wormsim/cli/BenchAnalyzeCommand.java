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
import org.wormsim.video.DecoderThreads;
import org.wormsim.video.FrameSource;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim bench analyze CLIP}: frames/s of decoding alone and of the whole pipeline (decode
 * thread + analysis thread, no files written) on the same clip in one run. First one decoding pass
 * and one pipeline pass, "cold": the latter includes the JIT compiling the analyzer (what a
 * single-clip {@code analyze} pays). Then {@value #ROUNDS} rounds, each decoding alone and then
 * running the pipeline; the medians are the steady state later clips of a batch run at, "warm",
 * and the warm pipeline is compared with the median decode-only pass (both past the JIT's warm-up,
 * which speeds decoding up too). Decoding alone is timed with FFmpeg's own thread count and, when
 * the pipeline decodes on one thread ({@link DecoderThreads#BESIDE_ANALYSIS}), that way too; the
 * percentages compare with the faster of the two. Timing starts once the source is open (native
 * libraries loaded). CPU time is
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

    @Option(names = "--decoder-threads", paramLabel = "MODE", defaultValue = "beside-analysis",
            description = "How the pipeline decodes: beside-analysis (default, as analyze does: one FFmpeg thread for frames of <= 0.5 MP) or auto (FFmpeg's own thread count).")
    private String decoderThreadsName;

    private DecoderThreads decoderThreads;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    /** One timed run of the whole pipeline. */
    private record Pass(int frames, long ok, double wallS, double cpuS) {
    }

    private Pass pipeline(AnalyzerConfig cfg, double f, int[] range, PrintWriter out) throws java.io.IOException {
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1], decoderThreads)) {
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

    /** Measured rounds after the warm-up: each decodes alone, then runs the whole pipeline. */
    static final int ROUNDS = 3;

    private Pass decodeOnly(AnalyzerConfig cfg, double f, int[] range, DecoderThreads threads) {
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1], threads)) {
            long t0 = System.nanoTime();
            long c0 = cpuNs();
            int decoded = 0;
            while (src.next() != null) {
                decoded++;
            }
            return new Pass(decoded, decoded, (System.nanoTime() - t0) / 1e9, (cpuNs() - c0) / 1e9);
        }
    }

    /** The pass with the median frames/s. */
    private static Pass median(List<Pass> passes) {
        List<Pass> sorted = new ArrayList<>(passes);
        sorted.sort(java.util.Comparator.comparingDouble(p -> p.frames() / p.wallS()));
        return sorted.get(sorted.size() / 2);
    }

    @Override
    public Integer call() throws Exception {
        decoderThreads = switch (decoderThreadsName) {
            case "auto" -> DecoderThreads.AUTO;
            case "beside-analysis" -> DecoderThreads.BESIDE_ANALYSIS;
            default -> throw new CommandLine.ParameterException(spec.commandLine(),
                    "--decoder-threads: must be auto or beside-analysis, got '" + decoderThreadsName + "'");
        };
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
        boolean oneThread;
        try (FrameSource src = FrameSource.open(clip, cfg.input().roiBox(), f, range[0], range[1])) {
            oneThread = decoderThreads.oneThread(src.width(), src.height());
        }
        Pass firstDecode = decodeOnly(cfg, f, range, DecoderThreads.AUTO);
        Pass cold = pipeline(cfg, f, range, out);
        List<Pass> decodes = new ArrayList<>();
        List<Pass> singles = new ArrayList<>();
        List<Pass> warms = new ArrayList<>();
        for (int r = 0; r < ROUNDS; r++) {
            decodes.add(decodeOnly(cfg, f, range, DecoderThreads.AUTO));
            if (oneThread) {
                singles.add(decodeOnly(cfg, f, range, DecoderThreads.BESIDE_ANALYSIS));
            }
            warms.add(pipeline(cfg, f, range, out));
        }
        Pass decode = median(decodes);
        Pass warm = median(warms);
        double dFps = decode.frames() / decode.wallS();
        int cores = Runtime.getRuntime().availableProcessors();
        out.println("clip: " + clip + (roi == null ? "" : " (ROI " + roi + ")") + ", threshold " + cfg.threshold().method()
                + ", " + cores + " cores, load average " + String.format(Locale.ROOT, "%.1f",
                        java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage()));
        out.println(String.format(Locale.ROOT, "decode only, first:    %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame)",
                firstDecode.frames(), firstDecode.wallS(), firstDecode.frames() / firstDecode.wallS(),
                1000 * firstDecode.cpuS() / Math.max(1, firstDecode.frames())));
        out.println(String.format(Locale.ROOT, "decode only:           %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame; median of %d; FFmpeg's own thread count)",
                decode.frames(), decode.wallS(), dFps, 1000 * decode.cpuS() / Math.max(1, decode.frames()), ROUNDS));
        if (oneThread) {
            Pass single = median(singles);
            double sFps = single.frames() / single.wallS();
            out.println(String.format(Locale.ROOT, "decode only, 1 thread: %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame; median of %d; as the pipeline decodes frames of <= 0.5 MP)",
                    single.frames(), single.wallS(), sFps, 1000 * single.cpuS() / Math.max(1, single.frames()), ROUNDS));
            dFps = Math.max(dFps, sFps);
        }
        print(out, "whole pipeline, cold:", cold, dFps);
        print(out, "whole pipeline, warm:", warm, dFps);
        out.flush();
        return 0;
    }
}
