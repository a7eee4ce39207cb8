package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.base.ExitCode;
import org.wormsim.io.ClipLoader;
import org.wormsim.report.ComparisonReport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim compare --sim RUN... --video CLIP... [--id ID,...] --out REPORT}: simulated and
 * filmed skeletons in one HTML report ({@link ComparisonReport}); an input that cannot be read is
 * reported in one line and left out (exit 1), and when a side keeps no clip the exit code is 2.
 */
@Command(name = "compare", mixinStandardHelpOptions = true,
        description = "Compare simulations with videos: HTML report with plots and a feature table.")
public final class CompareCommand implements Callable<Integer> {
    @Option(names = "--sim", required = true, arity = "1..*", paramLabel = "RUN",
            description = "simulate output folders or skeleton/WCON files")
    private List<Path> sims;

    @Option(names = "--video", required = true, arity = "1..*", paramLabel = "CLIP",
            description = "skeleton/WCON files of filmed worms (from skeletonize) or folders of them")
    private List<Path> videos;

    @Option(names = "--out", required = true, paramLabel = "REPORT", description = "report folder")
    private Path out;

    @picocli.CommandLine.Mixin
    private MotionOptions motion = new MotionOptions();

    @Option(names = "--id", split = ",", paramLabel = "ID", description = "only these worm ids of WCON inputs (default: every worm)")
    private List<String> ids = new ArrayList<>();

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        ComparisonReport.Outcome r = new ComparisonReport(new ClipLoader(ids), motion.measurement()).write(sims, videos, out);
        PrintWriter err = spec.commandLine().getErr();
        r.failed().forEach(m -> err.println("wormsim: " + m));
        err.flush();
        spec.commandLine().getOut().println("report: " + out.resolve("index.html") + " (" + r.files().size() + " files, "
                + r.simulations() + " simulation and " + r.videos() + " video clips)");
        return r.failed().isEmpty() ? 0 : ExitCode.PARTIAL.code();
    }
}
