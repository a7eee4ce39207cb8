package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.Stats;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Per-clip feature summaries ({@code *.summary.csv}, read back by {@code fit} and {@code sweep})
 * of random sliding worms: a written summary reads back as the clip's statistics, and any damage
 * to it is read or refused in one line naming the file.
 */
class FeatureTablesPropertyTest {
    private final Path dir = FileMutations.scratch("summary");
    /** The summaries of 20 clips, the bases of the damaged files. */
    private final List<String> summaries = java.util.stream.LongStream.range(0, 20)
            .mapToObj(k -> FeatureTables.summary(clip(k))).toList();

    /** 8–20 frames of a three-point worm sliding at a random speed, some frames lost. */
    private static ClipFeatures clip(long seed) {
        Random r = new Random(seed);
        double v = 50 + 300 * r.nextDouble();
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0, n = 8 + r.nextInt(13); i < n; i++) {
            double t = i * 0.2;
            double x = v * t;
            frames.add(r.nextInt(6) == 0 ? new SkeletonFrame(i, t, FrameStatus.LOOP, null)
                    : SkeletonFrame.ok(i, t, Spine.of(new double[] {x, 0, x - 500, 20 * r.nextDouble(), x - 1000, 0})));
        }
        return FeatureExtractor.extract(new SkeletonSeries(LengthUnit.UM, 3, 5, "uniform", Map.of(), frames));
    }

    @Property(tries = 50)
    void aWrittenSummaryReadsBackAsTheClipsStatistics(@ForAll long seed) throws Exception {
        ClipFeatures c = clip(seed);
        Path f = dir.resolve("clip.summary.csv");
        FeatureTables.writeSummary(f, c);
        FeatureTables.Summary s = FeatureTables.readSummary(f);
        assertEquals(c.stats().keySet(), s.frameStats().keySet());
        for (Map.Entry<String, Stats> e : c.stats().entrySet()) {
            assertEquals(e.getValue().n(), s.frameStats().get(e.getKey()).n(), e.getKey());
            double mean = e.getValue().mean();
            double back = s.frameStats().get(e.getKey()).mean();
            if (Double.isNaN(mean)) {
                assertTrue(Double.isNaN(back), e.getKey() + ": a mean of no values reads back as NaN, got " + back);
            } else {
                assertEquals(mean, back, 1e-6 + 1e-9 * Math.abs(mean), e.getKey());
            }
        }
        assertEquals(c.clipValues().keySet(), s.clipValues().keySet());
    }

    @Property(tries = 1000)
    void aDamagedSummaryIsReadOrRefusedInOneLineNamingIt(@ForAll long seed) throws Exception {
        FileMutations.Mutant m = FileMutations.mutate(
                summaries.get((int) Math.floorMod(seed, 20L)).getBytes(StandardCharsets.UTF_8), seed);
        Path f = dir.resolve("damaged.summary.csv");
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description(), () -> FeatureTables.readSummary(f));
    }
}
