package org.wormsim.report;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.wormsim.base.InputException;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.Measurement;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.FeatureTables;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Simulated and filmed worms measured by the one feature extractor, every worm of a WCON file its
 * own clip ({@link ClipLoader}), and written as an HTML report with plots and a feature table
 * ({@link Comparison}, {@link HtmlReport}). An input that cannot be measured is left out and said
 * so; the report is written while each side keeps a clip. Clips cut into different segmentations
 * get a note, since per-joint bends compare only within one.
 */
public final class ComparisonReport {
    /**
     * The report written.
     *
     * @param files the files written
     * @param simulations simulation clips in it
     * @param videos video clips in it
     * @param failed why each left-out input or clip was left out
     */
    public record Outcome(List<String> files, int simulations, int videos, List<String> failed) {
    }

    private final ClipLoader loader;
    private final Measurement measurement;
    private final Set<String> segmentations = new TreeSet<>();
    private final List<String> failed = new ArrayList<>();
    private final List<String> notes = new ArrayList<>();

    public ComparisonReport(ClipLoader loader, Measurement measurement) {
        this.loader = loader;
        this.measurement = measurement;
    }

    /** Measures both sides and writes the report into {@code out}; throws when a side has no clip left. */
    public Outcome write(List<Path> sims, List<Path> videos, Path out) throws IOException {
        List<FeatureTables.Named> s = measure(sims);
        List<FeatureTables.Named> v = measure(videos);
        if (s.isEmpty() || v.isEmpty()) {
            throw new InputException((s.isEmpty() ? "--sim" : "--video") + ": no input could be measured"
                    + (failed.isEmpty() ? "" : " (" + String.join("; ", failed) + ")"));
        }
        if (segmentations.size() > 1) {
            notes.add("the clips use different segmentations " + segmentations + "; a bend angle grows with the"
                    + " lengths of the two segments it joins, so per-joint bends compare only within one segmentation"
                    + " (skeletonize --uniform N, or Table 1 for both)");
        }
        List<String> files = HtmlReport.write(new Comparison(s, v), notes, out);
        return new Outcome(files, s.size(), v.size(), List.copyOf(failed));
    }

    private List<FeatureTables.Named> measure(List<Path> inputs) {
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
                FeatureExtractor.Stretches m = measurement.measure(series);
                if (m.features() == null) {
                    failed.add(FeaturesReport.noForwardStretch(clip, measurement));
                    continue;
                }
                if (measurement.forwardOnly()) {
                    notes.add(clip.name() + " measured over " + Measurement.describe(m));
                }
                out.add(new FeatureTables.Named(clip.name(), m.features()));
            }
        }
        return out;
    }
}
