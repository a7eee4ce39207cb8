package org.wormsim.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.base.CpuClock;
import org.wormsim.clip.ClipProgress;
import org.wormsim.clip.FramePipeline;
import org.wormsim.video.FrameSource;

/**
 * Frames per second of decoding alone and of the analysis pipeline (decode, prepare and analysis
 * threads; {@link FramePipeline#analyse}: what {@code analyze} runs with the same settings, the
 * plate path of every worm or the largest region's with {@code plate.worms} 1, the pose fits, and
 * the stage motion when the mode or auto's probe turns it on, or the clip's stage log; no files
 * written) on one clip, in one process. With several worms the "ok" count is of worm-frames with a centre line. First one
 * decoding pass and one pipeline pass, "cold": the latter includes the JIT compiling the analyzer
 * (what a single-clip {@code analyze} pays). Then unmeasured passes of both until the JIT is quiet
 * (it compiles for less than {@value #QUIET_JIT_MS} ms in one; at most {@value #MAX_WARM_UPS}
 * passes), then {@value #ROUNDS} rounds, each decoding alone and then running the pipeline. The
 * medians are the steady state later clips of a batch run at, "warm", and the warm pipeline is
 * compared with the median decode-only pass (both past the JIT's warm-up, which speeds decoding up
 * too). Timing starts once the source is open (native libraries loaded). CPU time is the whole
 * process's, so it shows the cost per frame whatever else loads the machine.
 */
public final class AnalyzerBench {
    /** Measured rounds after the warm-up: each decodes alone, then runs the whole pipeline. */
    public static final int ROUNDS = 3;
    /** Warm-up ends once the JIT compiles for less than this during a decode-and-pipeline pass, ms. */
    public static final double QUIET_JIT_MS = 5;
    /** At most this many warm-up passes. */
    public static final int MAX_WARM_UPS = 12;

    /**
     * One timed pass over the clip: frames, frames with a centre line, wall and process CPU
     * seconds, what the pose fit did (empty when it fitted nothing, and for decode-only), and what
     * the stage motion did (empty for decode-only).
     */
    public record Pass(int frames, long ok, double wallS, double cpuS, String coils, String stage) {
        public double fps() {
            return frames / wallS;
        }

        public double cpuMsPerFrame() {
            return 1000 * cpuS / Math.max(1, frames);
        }
    }

    /**
     * The figures of one bench run.
     *
     * @param firstDecode the first decode-only pass
     * @param cold the first pipeline pass
     * @param warmUps warm-up passes run
     * @param lastWarmUpJitMs JIT compilation time during the last of them, ms
     * @param decode the median warm decode-only pass
     * @param warm the median warm pipeline pass
     * @param stages which stages ran, for the header
     */
    public record Report(Pass firstDecode, Pass cold, int warmUps, double lastWarmUpJitMs, Pass decode, Pass warm,
            String stages) {
        /** The report as printed by {@code bench analyze}, after its header line. */
        public List<String> lines() {
            List<String> out = new ArrayList<>();
            out.add(String.format(Locale.ROOT, "decode only, first:    %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame)",
                    firstDecode.frames(), firstDecode.wallS(), firstDecode.fps(), firstDecode.cpuMsPerFrame()));
            out.add(String.format(Locale.ROOT, "decode only:           %d frames in %.2f s = %.0f frames/s (CPU %.2f ms/frame; median of %d)",
                    decode.frames(), decode.wallS(), decode.fps(), decode.cpuMsPerFrame(), ROUNDS));
            out.add(String.format(Locale.ROOT, "warm-up: %d passes of decode-only and pipeline, until the JIT compiled for %.0f ms in one (< %.0f ms%s)",
                    warmUps, lastWarmUpJitMs, QUIET_JIT_MS, lastWarmUpJitMs >= QUIET_JIT_MS
                            ? ", not reached: stopped at " + MAX_WARM_UPS : ""));
            out.add(pipelineLine("whole pipeline, cold:", cold));
            out.add(pipelineLine("whole pipeline, warm:", warm));
            return out;
        }

        private String pipelineLine(String label, Pass p) {
            return String.format(Locale.ROOT, "%s %d frames in %.2f s = %.0f frames/s (%.0f%% of decode-only; CPU %.2f ms/frame; %d ok)%s",
                    label, p.frames(), p.wallS(), p.fps(), 100 * p.fps() / decode.fps(), p.cpuMsPerFrame(), p.ok(),
                    p.coils().isEmpty() ? "" : "; " + p.coils());
        }
    }

    private final Path clip;
    private final AnalyzerConfig config;

    /** @param config the settings the clip is analysed with (its ROI, frames and frame rate among them) */
    public AnalyzerBench(Path clip, AnalyzerConfig config) {
        this.clip = clip;
        this.config = config;
    }

    /** Runs the passes described in the class comment. */
    public Report run() throws IOException {
        Pass firstDecode = decodeOnly();
        Pass cold = pipeline();
        int warmUps = 0;
        double jitMs;
        do {
            long jit0 = CpuClock.jitMs();
            decodeOnly();
            pipeline();
            warmUps++;
            jitMs = CpuClock.jitMs() - jit0;
        } while (jitMs >= QUIET_JIT_MS && warmUps < MAX_WARM_UPS);
        List<Pass> decodes = new ArrayList<>();
        List<Pass> warms = new ArrayList<>();
        for (int r = 0; r < ROUNDS; r++) {
            decodes.add(decodeOnly());
            warms.add(pipeline());
        }
        Pass warm = median(warms);
        return new Report(firstDecode, cold, warmUps, jitMs, median(decodes), warm, stages(warm.stage()));
    }

    /** The stages the pipeline passes ran, as {@code analyze} would. */
    private String stages(String stageNote) {
        String worms = config.plate().single() ? "largest region, skeleton"
                : "plate path (worm regions, tracking, a skeleton per worm)";
        String coils = !config.coils().enabled() ? "pose fits off" : "pose fits on";
        String stage = stageNote.isEmpty() ? "stage motion off" : stageNote;
        return "stages: decode, prepare (polarity, background map), " + worms + ", " + coils + ", " + stage;
    }

    private FrameSource open() {
        AnalyzerConfig.Input in = config.input();
        return FrameSource.open(clip, in.roi(), in.hasFps() ? in.fps() : Double.NaN, in.frames());
    }

    private Pass pipeline() throws IOException {
        try (FrameSource src = open()) {
            FrameAnalyzer a = new FrameAnalyzer(config, src.roi());
            long t = System.nanoTime();
            long c = CpuClock.processNs();
            double fps = config.input().hasFps() ? config.input().fps() : src.nativeFps();
            FramePipeline.Run r = FramePipeline.analyse(clip, src, a, config, fps, ClipProgress.NONE);
            String tracks = config.plate().single() ? "" : r.tracks() + (r.tracks() == 1 ? " track" : " tracks");
            String stage = r.stageMsPerFrame() > 0
                    ? String.format(Locale.ROOT, "stage motion %.2f ms CPU a frame", r.stageMsPerFrame()) : "";
            String notes = String.join("; ", java.util.stream.Stream.of(tracks, r.coils(), stage).filter(x -> !x.isEmpty())
                    .toList());
            return new Pass(r.frames(), r.okFrames(), (System.nanoTime() - t) / 1e9,
                    (CpuClock.processNs() - c) / 1e9, notes, r.stage());
        }
    }

    private Pass decodeOnly() {
        try (FrameSource src = open()) {
            long t0 = System.nanoTime();
            long c0 = CpuClock.processNs();
            int decoded = 0;
            while (src.next() != null) {
                decoded++;
            }
            return new Pass(decoded, decoded, (System.nanoTime() - t0) / 1e9, (CpuClock.processNs() - c0) / 1e9, "", "");
        }
    }

    /** The pass with the median frames/s. */
    private static Pass median(List<Pass> passes) {
        List<Pass> sorted = new ArrayList<>(passes);
        sorted.sort(Comparator.comparingDouble(Pass::fps));
        return sorted.get(sorted.size() / 2);
    }
}
