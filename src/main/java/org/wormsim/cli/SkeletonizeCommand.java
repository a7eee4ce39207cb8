package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.base.ExitCode;
import org.wormsim.base.InputException;
import org.wormsim.clip.Skeletonization;
import org.wormsim.io.CentreLineInputs;
import org.wormsim.io.ModelConfigs;
import org.wormsim.skeleton.Segmentation;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim skeletonize FILE|FOLDER... [--uniform N] --out DIR}: head-tagged centre-line files
 * to skeleton files in Table 1 proportions or N equal pieces ({@link Skeletonization}); in a batch
 * each failure is reported and the others still run.
 */
@Command(name = "skeletonize", mixinStandardHelpOptions = true,
        description = "Cut head-tagged centre-line files into skeleton files (Table 1 proportions, or --uniform N).")
public final class SkeletonizeCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "FILE|FOLDER", description = "*.body.txt files or folders of them")
    private List<Path> inputs;

    @Option(names = "--uniform", paramLabel = "N", description = "N equal pieces instead of Table 1 proportions")
    private Integer uniform;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output folder")
    private Path out;

    @Option(names = "--wcon-zip", description = "Write the WCON output zipped (NAME.wcon.zip), for large outputs.")
    private boolean wconZip;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Segmentation seg = uniform == null ? Segmentation.table1(ModelConfigs.defaults().body())
                : Skeletonization.uniform(uniform);
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<Path> files = CentreLineInputs.resolve(inputs);
        Skeletonization skeletonization = new Skeletonization(seg, out, wconZip);
        int failed = 0;
        for (Path f : files) {
            try {
                stdout.println(skeletonization.run(f));
            } catch (InputException e) {
                if (files.size() == 1) {
                    throw e;
                }
                err.println("wormsim: " + e.getMessage());
                failed++;
            }
        }
        err.flush();
        return failed == 0 ? 0 : failed == files.size() ? ExitCode.USAGE.code() : ExitCode.PARTIAL.code();
    }
}
