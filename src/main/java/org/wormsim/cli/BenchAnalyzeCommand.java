package org.wormsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.base.CpuClock;
import org.wormsim.bench.AnalyzerBench;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code wormsim bench analyze CLIP}: decode-only and whole-pipeline frames/s on one clip ({@link AnalyzerBench}). */
@Command(name = "analyze", mixinStandardHelpOptions = true,
        description = "Benchmark the analyzer: decode-only and whole-pipeline frames/s on one clip.")
public final class BenchAnalyzeCommand implements Callable<Integer> {
    @Parameters(paramLabel = "CLIP", description = "A video file or image folder.")
    private Path clip;

    @CommandLine.Mixin
    private AnalyzerOptions analyzer = new AnalyzerOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        AnalyzerConfig cfg = analyzer.settings();
        AnalyzerBench.Report r = new AnalyzerBench(clip, cfg).run();
        PrintWriter out = spec.commandLine().getOut();
        out.println("clip: " + clip + (cfg.input().roi().wholeFrame() ? "" : " (ROI " + cfg.input().roi() + ")")
                + ", threshold " + cfg.threshold().method().name().toLowerCase(Locale.ROOT)
                + ", worms " + cfg.plate().worms() + (cfg.plate().single() ? " (largest region)" : " (plate path)") + ", "
                + Runtime.getRuntime().availableProcessors() + " cores, load average "
                + String.format(Locale.ROOT, "%.1f", CpuClock.loadAverage()));
        out.println(r.stages());
        r.lines().forEach(out::println);
        out.flush();
        return 0;
    }
}
