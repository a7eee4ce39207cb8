package org.wormsim.cli;

import org.wormsim.base.ExitCode;

import org.wormsim.io.ModelConfigs;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.headtag.RunCheck;
import org.wormsim.io.CentreLineFile;
import org.wormsim.base.InputException;
import org.wormsim.io.SkeletonFile;
import org.wormsim.base.Version;
import org.wormsim.io.Wcon;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import org.wormsim.io.CentreLineInputs;
/**
 * {@code wormsim skeletonize FILE|FOLDER... [--uniform N] --out DIR}: orients each head-tagged
 * centre-line file head → tail ({@link HeadTracker}, runs after long gaps checked by {@link RunCheck}) and cuts every path into Table 1 pieces (or N equal
 * ones), writing {@code <clip>.skeleton.csv} and {@code <clip>.wcon} (head "L"; {@code .wcon.zip} with {@code --wcon-zip}). Untagged body
 * files are refused with a message saying how to tag them.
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
        if (uniform != null && uniform < 2) {
            throw new InputException("--uniform needs N >= 2, got " + uniform);
        }
        Segmentation seg = uniform == null ? Segmentation.table1(ModelConfigs.defaults().body())
                : Segmentation.uniform(uniform);
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<Path> files = CentreLineInputs.resolve(inputs);
        int failed = 0;
        for (Path f : files) {
            try {
                stdout.println(one(f, seg));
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

    private String one(Path file, Segmentation seg) throws IOException {
        CentreLineRecording rec = CentreLineFile.read(file);
        HeadTag tag = rec.headTag();
        if (tag == null) {
            throw new InputException(file + ": no head tag; tag it first: 'wormsim tag " + file
                    + " --head x,y' (pixel position of the head end), 'wormsim tag FOLDER --auto', or the tagging"
                    + " window 'wormsim tag FOLDER'");
        }
        HeadTracker.Result tracked = RunCheck.apply(new HeadTracker().track(rec.frames(), tag), rec.fps());
        Map<String, String> prov = new LinkedHashMap<>();
        prov.put("program", "wormsim skeletonize " + Version.get());
        prov.put("centre_line_file", file.toString());
        prov.put("head_tag", String.format(Locale.ROOT, "frame=%d x=%s y=%s source=%s confidence=%s", tag.frame(),
                tag.xPx(), tag.yPx(), tag.source().name().toLowerCase(Locale.ROOT), tag.confidence()));
        prov.put("head_tracking", String.format(Locale.ROOT, "max_jump=%s body lengths, ratio=%s; tracked=%d"
                + " reacquired=%d reoriented=%d undecided=%d no_path=%d; runs=%d", HeadTracker.DEFAULT_MAX_JUMP,
                HeadTracker.DEFAULT_RATIO, tracked.count(HeadTracker.Decision.TRACKED),
                tracked.count(HeadTracker.Decision.REACQUIRED), tracked.count(HeadTracker.Decision.REORIENTED),
                tracked.count(HeadTracker.Decision.UNDECIDED), tracked.count(HeadTracker.Decision.NO_PATH),
                tracked.runs().size()));
        CentreLineRecording oriented = rec.withFrames(tracked.frames());
        SkeletonSeries s = Skeletonizer.of(oriented, seg, prov);
        String name = CentreLineInputs.stem(file);
        Path csv = out.resolve(name + SkeletonFile.SUFFIX);
        SkeletonFile.write(csv, s);
        Wcon.write(out.resolve(Wcon.fileName(name, wconZip)), s, Wcon.Head.L);
        return String.format(Locale.ROOT, "%s: %d frames, %d skeletons (%s, %s), head unknown in %d -> %s", file,
                s.frames().size(), s.okCount(), seg, s.unit().token(), tracked.count(HeadTracker.Decision.UNDECIDED),
                csv);
    }
}
