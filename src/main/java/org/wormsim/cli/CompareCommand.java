package org.wormsim.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.FeatureTables;
import org.wormsim.io.InputException;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.report.Comparison;
import org.wormsim.report.HtmlReport;
import org.wormsim.skeleton.SkeletonSeries;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim compare --sim RUN... --video CLIP... --out REPORT}: measures simulated and filmed
 * skeletons with one extractor and writes an HTML report with plots and a feature table
 * ({@link HtmlReport}).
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

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Set<String> segmentations = new TreeSet<>();
        List<String> notes = new ArrayList<>();
        List<FeatureTables.Named> s = measure(sims, segmentations, notes);
        List<FeatureTables.Named> v = measure(videos, segmentations, notes);
        Comparison c = new Comparison(s, v);
        if (segmentations.size() > 1) {
            notes.add("the clips use different segmentations " + segmentations + "; a bend angle grows with the"
                    + " lengths of the two segments it joins, so per-joint bends compare only within one segmentation"
                    + " (skeletonize --uniform N, or Table 1 for both)");
        }
        List<String> files = HtmlReport.write(c, notes, out);
        spec.commandLine().getOut().println("report: " + out.resolve("index.html") + " (" + files.size() + " files, "
                + s.size() + " simulation and " + v.size() + " video clips)");
        return 0;
    }

    private List<FeatureTables.Named> measure(List<Path> inputs, Set<String> segmentations, List<String> notes) {
        List<FeatureTables.Named> out = new ArrayList<>();
        for (SkeletonInputs.Input in : SkeletonInputs.resolve(inputs)) {
            SkeletonSeries series = SkeletonInputs.load(in.file());
            // the simulator's points are its joints, which sit at the body's (Table 1) proportions
            String seg = series.segmentation().equals("simulated joints") ? "table1" : series.segmentation();
            segmentations.add(seg + " " + (series.points() - 1) + " pieces");
            FeatureExtractor.Stretches m = motion.measure(series);
            if (m.features() == null) {
                throw new InputException(in.file() + ": no forward stretch of at least " + motion.minSeconds()
                        + " s (--motion forward)");
            }
            if (motion.forwardOnly()) {
                notes.add(String.format(java.util.Locale.ROOT, "%s measured over %d forward stretch%s, %.1f s",
                        in.name(), m.stretches().size(), m.stretches().size() == 1 ? "" : "es", m.seconds()));
            }
            out.add(new FeatureTables.Named(in.name(), m.features()));
        }
        return out;
    }
}
