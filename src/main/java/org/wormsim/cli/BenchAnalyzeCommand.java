package org.wormsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.base.FrameRange;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.video.FrameSource;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

import org.wormsim.clip.ClipProgress;
import org.wormsim.clip.FramePipeline;
/**
 * {@code wormsim bench analyze CLIP}: frames/s of decoding alone and of the whole pipeline (decode,
 * prepare and analysis threads, no files written) on the same clip in one run. First one decoding pass
 * and one pipeline pass, "cold": the latter includes the JIT compiling the analyzer (what a
 * single-clip {@code analyze} pays). Then unmeasured passes of both until the JIT is quiet (compiles
 * for less than {@value #QUIET_JIT_MS} ms in one, at most {@value #MAX_WARM_UPS} passes: it goes on
 * recompiling the stages for several passes), then {@value #ROUNDS} rounds, each decoding alone and
 * then running the pipeline; the medians are the steady state later clips of a batch run at, "warm",
 * and the warm pipeline is compared with the median decode-only pass (both past the JIT's warm-up,
 * which speeds decoding up too). Timing starts once the source is open (native libraries loaded).
 * CPU time is the whole process's, so it shows the cost per frame whatever else loads the machine.
 */
@Command(name = "analyze", mixinStandardHelpOptions = true,
        description = "Benchmark the analyzer: decode-only and whole-pipeline frames/s on one clip.")
public final class BenchAnalyzeCommand implements Callable<Integer> {
    @Parameters(paramLabel = "CLIP", description = "A video file or image folder.")
    private Path clip;

    @CommandLine.Mixin
    private AnalyzerOptions analyzer = new AnalyzerOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    /** One timed run of the whole pipeline. */
    private record Pass(int frames, long ok, double wallS, double cpuS) {
    }

    private Pass pipeline(AnalyzerConfig cfg, double f, FrameRange range, PrintWriter out) throws java.io.IOException {
        try (FrameSource src = FrameSource.open(clip, cfg.input().roi(), f, range)) {
            FrameAnalyzer a = new FrameAnalyzer(cfg, src.roi());
            long t = System.nanoTime();
            long c = cpuNs();
            List<CentreLineFrame> frames = FramePipeline.run(src, a, (fr, an) -> { }, ClipProgress.NONE);
            return new Pass(frames.size(), frames.stream().filter(CentreLineFrame::ok).count(), (System.nanoTime() - t) / 1e9,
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

    private Pass decodeOnly(AnalyzerConfig cfg, double f, FrameRange range) {
        try (FrameSource src = FrameSource.open(clip, cfg.input().roi(), f, range)) {
            long t0 = System.nanoTime();
            long c0 = cpuNs();
            int decoded = 0;
            while (src.next() != null) {
                decoded++;
            }
            return new Pass(decoded, decoded, (System.nanoTime() - t0) / 1e9, (cpuNs() - c0) / 1e9);
        }
    }

    /** Warm-up ends once the JIT compiles for less than this during a decode-and-pipeline pass, ms. */
    static final double QUIET_JIT_MS = 5;
    /** At most this many warm-up passes. */
    static final int MAX_WARM_UPS = 12;

    /** The JIT's total compilation time so far, ms (0 when the JVM does not report it). */
    private static long jitMs() {
        java.lang.management.CompilationMXBean c = java.lang.management.ManagementFactory.getCompilationMXBean();
        return c != null && c.isCompilationTimeMonitoringSupported() ? c.getTotalCompilationTime() : 0;
    }

    /** The pass with the median frames/s. */
    private static Pass median(List<Pass> passes) {
        List<Pass> sorted = new ArrayList<>(passes);
        sorted.sort(java.util.Comparator.comparingDouble(p -> p.frames() / p.wallS()));
        return sorted.get(sorted.size() / 2);
    }

    @Override
    public Integer call() throws Exception {
        AnalyzerConfig cfg = analyzer.settings();
        double f = cfg.input().hasFps() ? cfg.input().fps() : Double.NaN;
        FrameRange range = cfg.input().frames();
        PrintWriter out = spec.commandLine().getOut();
        Pass firstDecode = decodeOnly(cfg, f, range);
        Pass cold = pipeline(cfg, f, range, out);
        int warmUps = 0;
        double jitMs;
        do {
            long jit0 = jitMs();
            decodeOnly(cfg, f, range);
            pipeline(cfg, f, range, out);
            warmUps++;
            jitMs = jitMs() - jit0;
        } while (jitMs >= QUIET_JIT_MS && warmUps < MAX_WARM_UPS);
        List<Pass> decodes = new ArrayList<>();
        List<Pass> warms = new ArrayList<>();
        for (int r = 0; r < ROUNDS; r++) {
            decodes.add(decodeOnly(cfg, f, range));
            warms.add(pipeline(cfg, f, range, out));
        }
        Pass decode = median(decodes);
        Pass warm = median(warms);
        double dFps = decode.frames() / decode.wallS();
        int cores = Runtime.getRuntime().availableProcessors();
        out.println("clip: " + clip + (cfg.input().roi().wholeFrame() ? "" : " (ROI " + cfg.input().roi() + ")")
                + ", threshold " + cfg.threshold().method().name().toLowerCase(Locale.ROOT)
                + ", " + cores + " cores, load average " + String.format(Locale.ROOT, "%.1f",
                        java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage()));
        out.println(String.format(Locale.ROOT, "decode only, first:    %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame)",
                firstDecode.frames(), firstDecode.wallS(), firstDecode.frames() / firstDecode.wallS(),
                1000 * firstDecode.cpuS() / Math.max(1, firstDecode.frames())));
        out.println(String.format(Locale.ROOT, "decode only:           %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame; median of %d)",
                decode.frames(), decode.wallS(), dFps, 1000 * decode.cpuS() / Math.max(1, decode.frames()), ROUNDS));
        out.println(String.format(Locale.ROOT, "warm-up: %d passes of decode-only and pipeline, until the JIT compiled for %.0f ms in one (< %.0f ms%s)",
                warmUps, jitMs, QUIET_JIT_MS, jitMs >= QUIET_JIT_MS ? ", not reached: stopped at " + MAX_WARM_UPS : ""));
        print(out, "whole pipeline, cold:", cold, dFps);
        print(out, "whole pipeline, warm:", warm, dFps);
        out.flush();
        return 0;
    }
}
