package org.wormsim.clip;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.analyzer.NativeMemory;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Roi;
import org.wormsim.cli.Main;
import org.wormsim.video.FrameSource;

/**
 * Run in a child JVM by {@link LongClipMemoryTest}: {@code CLIP single} analyses CLIP with the
 * single-worm pipeline (decode thread, prepare thread, analysis thread, as {@code analyze --worms
 * 1}), {@code CLIP plate OUT} with the whole plate path as {@code analyze} runs it by default, files
 * into OUT included; either prints the process's resident memory (VmRSS, kB) after every 500th
 * frame, one "frame kB" line each. JavaCPP is set up as {@link Main} sets it up.
 */
public final class MemoryProbe {
    private MemoryProbe() {
    }

    public static void main(String[] args) throws Exception {
        NativeMemory.configure(System.getProperties());
        AnalyzerConfig cfg = AnalyzerConfig.loader().load(null, List.of());
        PrintWriter out = new PrintWriter(System.out, true);
        int[] n = {0};
        if (args[1].equals("plate")) {
            new ClipAnalysis(cfg, false, false, new ClipProgress() {
                @Override
                public void start(String clip, int expectedFrames) {
                }

                @Override
                public void advance() {
                    if (++n[0] % 500 == 0) {
                        out.println(n[0] + " " + rssKb());
                    }
                }

                @Override
                public void finish() {
                }
            }).run(Path.of(args[0]), Path.of(args[2]));
            return;
        }
        try (FrameSource src = FrameSource.open(Path.of(args[0]), Roi.WHOLE_FRAME, 25, FrameRange.ALL)) {
            FrameAnalyzer a = new FrameAnalyzer(cfg, src.roi());
            FramePipeline.run(src, a, (f, r, line) -> {
                if (++n[0] % 500 == 0) {
                    out.println(n[0] + " " + rssKb());
                }
            }, ClipProgress.NONE);
        }
    }

    private static long rssKb() {
        try {
            for (String line : Files.readAllLines(Path.of("/proc/self/status"))) {
                if (line.startsWith("VmRSS:")) {
                    return Long.parseLong(line.replaceAll("[^0-9]", ""));
                }
            }
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        throw new IllegalStateException("no VmRSS in /proc/self/status");
    }
}
