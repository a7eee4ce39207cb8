package org.wormsim.clip;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.headtag.AutoHead;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.CentreLineInputs;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The clip pipeline's use cases as the end-to-end tests run them, through the services: a clip
 * analysed ({@link ClipAnalysis}), its head tagged automatically ({@link HeadTagging}), its centre
 * lines cut into skeletons ({@link Skeletonization}).
 */
public final class ClipPipeline {
    private ClipPipeline() {
    }

    /** The analyzer's defaults with each {@code key=value} of {@code sets} applied. */
    public static AnalyzerConfig settings(String... sets) {
        return AnalyzerConfig.loader().load(null, List.of(sets));
    }

    /** Analyses {@code clip} into {@code out} with {@code settings}; returns its centre lines. */
    public static CentreLineRecording analyze(Path clip, Path out, AnalyzerConfig settings) {
        try {
            ClipAnalysis.Outcome o = new ClipAnalysis(settings, false, false, ClipProgress.NONE).run(clip, out);
            return CentreLineFile.read(o.centreLineFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Tags every centre-line file of {@code folder} automatically; returns what {@code tag --auto}
     * prints: a line per clip, then the clips a person must tag, each on a line of its own after two spaces.
     */
    public static String tagAuto(Path folder) {
        HeadTagging tagging = new HeadTagging();
        StringBuilder b = new StringBuilder();
        for (Path f : CentreLineInputs.resolve(List.of(folder))) {
            b.append(tagging.auto(f, false)).append('\n');
        }
        b.append(String.format(Locale.ROOT, "%d clips need a person (confidence < %.2f):%n", tagging.needPerson().size(),
                AutoHead.PERSON_BELOW));
        for (Path f : tagging.needPerson()) {
            b.append("  ").append(f).append('\n');
        }
        return b.toString();
    }

    /** Skeletonizes every centre-line file of {@code folder} into {@code out}; returns the first clip's skeletons. */
    public static SkeletonSeries skeletonize(Path folder, Segmentation segmentation, Path out) {
        Skeletonization s = new Skeletonization(segmentation, out, false);
        SkeletonSeries first = null;
        try {
            for (Path f : CentreLineInputs.resolve(List.of(folder))) {
                s.run(f);
                SkeletonSeries series = SkeletonFile.read(out.resolve(CentreLineInputs.stem(f) + SkeletonFile.SUFFIX));
                first = first == null ? series : first;
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return first;
    }

    /**
     * {@code clip} analysed into {@code dir/body} with {@code settings}, tagged automatically and cut
     * into {@code segmentation} in {@code dir/sk}; returns the skeletons.
     */
    public static SkeletonSeries run(Path dir, Path clip, AnalyzerConfig settings, Segmentation segmentation) {
        analyze(clip, dir.resolve("body"), settings);
        tagAuto(dir.resolve("body"));
        return skeletonize(dir.resolve("body"), segmentation, dir.resolve("sk"));
    }

    /** The skeletonizer's default segmentation: the default body's Table 1 proportions. */
    public static Segmentation table1() {
        return Segmentation.table1(ModelConfigs.defaults().body());
    }
}
