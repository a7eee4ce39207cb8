package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.report.FeaturesReport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim features INPUT... [--id ID,...] --out DIR}: skeleton files, WCON files or folders of
 * them measured into feature tables ({@link FeaturesReport}); an input that cannot be read is
 * reported in one line and the others go on.
 */
@Command(name = "features", mixinStandardHelpOptions = true,
        description = "Compute locomotion features from skeleton files, WCON files or folders of them.")
public final class FeaturesCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "INPUT",
            description = "*.skeleton.csv, skeleton.csv, *.wcon, *.wcon.zip, or a folder holding them (e.g. a simulate output)")
    private List<Path> inputs;

    @Option(names = "--id", split = ",", paramLabel = "ID", description = "only these worm ids of WCON inputs (default: every worm)")
    private List<String> ids = new ArrayList<>();

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output folder")
    private Path out;

    @picocli.CommandLine.Mixin
    private MotionOptions motion = new MotionOptions();

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        FeaturesReport report = new FeaturesReport(new ClipLoader(ids), motion.measurement(), out);
        FeaturesReport.Outcome o = report.run(SkeletonInputs.resolve(inputs), stdout::println,
                e -> err.println("wormsim: " + e));
        err.flush();
        return o.exitCode();
    }
}
