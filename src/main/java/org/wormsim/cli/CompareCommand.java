package org.wormsim.cli;

import org.wormsim.base.ExitCode;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.FeatureTables;
import org.wormsim.base.InputException;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.report.Comparison;
import org.wormsim.report.HtmlReport;
import org.wormsim.skeleton.SkeletonSeries;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim compare --sim RUN... --video CLIP... [--id ID,...] --out REPORT}: measures simulated
 * and filmed skeletons with one extractor, every worm of a WCON file its own clip
 * ({@link ClipLoader}), over whole clips or with {@code --motion forward} their forward stretches,
 * and writes an HTML report with plots and a feature table
 * ({@link HtmlReport}). An input that cannot be read is reported in one line and left out; the
 * report is written while each side keeps a clip (exit 1 then), else exit 2.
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
        Set<String> segmentations = new TreeSet<>();
        ClipLoader loader = new ClipLoader(ids);
        List<String> failed = new ArrayList<>();
        List<String> notes = new ArrayList<>();
        List<FeatureTables.Named> s = measure(loader, sims, segmentations, failed, notes);
        List<FeatureTables.Named> v = measure(loader, videos, segmentations, failed, notes);
        PrintWriter err = spec.commandLine().getErr();
        failed.forEach(m -> err.println("wormsim: " + m));
        err.flush();
        if (s.isEmpty() || v.isEmpty()) {
            throw new InputException((s.isEmpty() ? "--sim" : "--video") + ": no input could be measured");
        }
        Comparison c = new Comparison(s, v);
        if (segmentations.size() > 1) {
            notes.add("the clips use different segmentations " + segmentations + "; a bend angle grows with the"
                    + " lengths of the two segments it joins, so per-joint bends compare only within one segmentation"
                    + " (skeletonize --uniform N, or Table 1 for both)");
        }
        List<String> files = HtmlReport.write(c, notes, out);
        spec.commandLine().getOut().println("report: " + out.resolve("index.html") + " (" + files.size() + " files, "
                + s.size() + " simulation and " + v.size() + " video clips)");
        return failed.isEmpty() ? 0 : ExitCode.PARTIAL.code();
    }

    private List<FeatureTables.Named> measure(ClipLoader loader, List<Path> inputs, Set<String> segmentations,
            List<String> failed, List<String> notes) {
        List<FeatureTables.Named> out = new ArrayList<>();
        for (SkeletonInputs.Input in : SkeletonInputs.resolve(inputs)) {
            List<ClipLoader.Clip> clips;
            try {
                clips = loader.load(in);
            } catch (InputException e) {
                failed.add(e.getMessage());
                continue;
            }
            for (ClipLoader.Clip clip : clips) {
                SkeletonSeries series = clip.series();
                // the simulator's points are its joints, which sit at the body's (Table 1) proportions
                String seg = series.segmentation().equals("simulated joints") ? "table1" : series.segmentation();
                segmentations.add(seg + " " + (series.points() - 1) + " pieces");
                FeatureExtractor.Stretches m = motion.measure(series);
                if (m.features() == null) {
                    failed.add(motion.noForwardStretch(clip));
                    continue;
                }
                if (motion.forwardOnly()) {
                    notes.add(clip.name() + " measured over " + MotionOptions.describe(m));
                }
                out.add(new FeatureTables.Named(clip.name(), m.features()));
            }
        }
        return out;
    }
}
