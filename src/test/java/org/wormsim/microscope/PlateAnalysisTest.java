package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.analyzer.PathDistance;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.TrackTable;
import org.wormsim.model.Body;
import org.wormsim.render.GlAssumptions;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;
import org.wormsim.skeleton.Spine;

/**
 * Rendered plates of 2, 10 and 30 worms with crossings, analysed at the defaults ({@code
 * plate.worms all}): every worm is found in ≥ 98 % of the frames it lies whole in the field (by a
 * track whose centre lines lie on it; or, while touching others, when at least as many tracks are
 * {@code touching} in that frame as the truth has worms touching that no line found, since a
 * touching frame holds no line to say which worm is where); no track ever holds a centre line of another worm while the worms are
 * apart (no identity swap outside touching episodes); and the centre lines, head-tagged at the
 * truth's head as a user would and cut into Table 1 points, are within the single-worm round
 * trip's bound of the truth (median point error ≤ 1.5 px, {@link RoundTripTest}). Figures:
 * docs/VALIDATION.md §10.
 */
class PlateAnalysisTest {
    private static final Body BODY = ModelConfigs.defaults().body();
    /** The worm's widest body, µm. */
    static final double WIDTH_UM = 2 * BODY.segments().stream().mapToDouble(g -> g.radiusUm()).max().orElseThrow();

    @ParameterizedTest(name = "{0} worms")
    @CsvSource({"2, 1024, 768, 4, 3", "10, 1024, 768, 6, 5", "30, 1280, 960, 8, 7"})
    void everyWormIsFoundAndKeepsItsIdentity(int worms, int width, int height, double umPerPx, long seed,
            @TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        var s = new MicroscopeClip.Settings(20, 5, width, height, umPerPx, Camera.FIXED, seed, Appearance.standard());
        Path clip = dir.resolve("plate.mp4");
        List<SkeletonSeries> truth = PlateClips.render(worms, s, clip);
        Path out = dir.resolve("analysis");
        ClipPipeline.analyze(clip, out, ClipPipeline.settings("input.fps=5"));
        Score sc = score(truth, out, "plate", WIDTH_UM / umPerPx);
        System.out.println(worms + " worms: " + sc);
        assertTrue(sc.worstFound() >= 0.98, "every worm found in ≥ 98 % of its frames: " + sc);
        assertEquals(0, sc.swaps(), "no track holds another worm's line while the worms are apart: " + sc);
        assertTrue(sc.medianPointErrorPx() <= 1.5, "median point error: " + sc);
    }

    /**
     * What the analysis of a plate got right.
     *
     * @param worstFound the least fraction of its whole-in-field frames in which a worm was placed
     * @param swaps track frames whose centre line lies on another worm than the track's, with the worms apart
     * @param medianPointErrorPx median distance of Table 1 points to the truth's, px, over frames of worms apart
     * @param tracks tracks kept
     * @param touchingFrames track frames marked touching
     */
    record Score(double worstFound, int swaps, double medianPointErrorPx, int tracks, int touchingFrames) {
        @Override
        public String toString() {
            return String.format(Locale.ROOT, "found ≥ %.3f, %d swaps, median point error %.2f px, %d tracks, %d touching",
                    worstFound, swaps, medianPointErrorPx, tracks, touchingFrames);
        }
    }

    static Score score(List<SkeletonSeries> truth, Path out, String name, double widthPx) {
        int n = truth.size();
        int frames = truth.get(0).frames().size();
        boolean[][] apart = new boolean[n][frames];
        for (int w = 0; w < n; w++) {
            for (int f = 0; f < frames; f++) {
                SkeletonFrame t = truth.get(w).frames().get(f);
                boolean alone = t.ok();
                for (int o = 0; o < n && alone; o++) {
                    SkeletonFrame u = truth.get(o).frames().get(f);
                    alone = o == w || !u.hasLine() || distance(t.spine(), u.spine()) > widthPx + 2;
                }
                apart[w][f] = alone;
            }
        }
        List<CentreLineRecording> recs = new ArrayList<>();
        for (TrackTable.Row r : TrackTable.read(out.resolve(name + TrackTable.SUFFIX))) {
            if (r.kept()) {
                recs.add(CentreLineFile.read(out.resolve(r.file())));
            }
        }
        int[][] found = new int[n][frames];
        int[] touchingTracks = new int[frames];
        int swaps = 0;
        int touching = 0;
        List<Double> errors = new ArrayList<>();
        for (CentreLineRecording rec : recs) {
            Map<Integer, Integer> votes = new HashMap<>();
            int[] label = new int[frames];
            for (CentreLineFrame c : rec.frames()) {
                label[c.index()] = c.hasLine() ? nearest(truth, c.index(), c.pathPx(), widthPx) : -1;
                if (label[c.index()] >= 0) {
                    votes.merge(label[c.index()], 1, Integer::sum);
                }
            }
            int worm = votes.entrySet().stream().max(Map.Entry.comparingByValue()).map(Map.Entry::getKey).orElse(-1);
            for (CentreLineFrame c : rec.frames()) {
                int f = c.index();
                if (c.status() == FrameStatus.TOUCHING) {
                    touching++;
                    touchingTracks[f]++;
                }
                if (worm >= 0 && c.status() != FrameStatus.NO_WORM && c.status() != FrameStatus.DECODE_ERROR) {
                    found[worm][f] = 1;
                }
                if (label[f] >= 0 && label[f] != worm && apart[label[f]][f]) {
                    swaps++;
                }
            }
            if (worm >= 0) {
                errors.addAll(pointErrors(rec, truth.get(worm), apart[worm]));
            }
        }
        for (int f = 0; f < frames; f++) {
            int truthTouching = 0;
            for (int w = 0; w < n; w++) {
                truthTouching += truth.get(w).frames().get(f).ok() && !apart[w][f] && found[w][f] == 0 ? 1 : 0;
            }
            for (int w = 0; w < n; w++) {
                if (truthTouching > 0 && touchingTracks[f] >= truthTouching && !apart[w][f]) {
                    found[w][f] = 1;
                }
            }
        }
        double worst = 1;
        StringBuilder missing = new StringBuilder();
        for (int w = 0; w < n; w++) {
            int whole = 0;
            int seen = 0;
            for (int f = 0; f < frames; f++) {
                if (truth.get(w).frames().get(f).ok()) {
                    whole++;
                    seen += found[w][f];
                    if (found[w][f] == 0) {
                        missing.append(' ').append(w + 1).append('@').append(f).append(apart[w][f] ? "" : "t");
                    }
                }
            }
            worst = Math.min(worst, whole == 0 ? 1 : seen / (double) whole);
        }
        System.out.println("not found (worm@frame, t: touching another):" + missing);
        double[] e = errors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return new Score(worst, swaps, e.length == 0 ? Double.NaN : e[e.length / 2], recs.size(), touching);
    }

    /** The truth worm whose centre line lies under {@code line} (mean distance within a body width), or −1. */
    private static int nearest(List<SkeletonSeries> truth, int f, Spine line, double widthPx) {
        int best = -1;
        double bestPx = widthPx;
        for (int w = 0; w < truth.size(); w++) {
            SkeletonFrame t = truth.get(w).frames().get(f);
            if (!t.hasLine()) {
                continue;
            }
            double sum = 0;
            for (int i = 0; i < line.size(); i++) {
                sum += PathDistance.nearest(line.x(i), line.y(i), t.spine())[0];
            }
            double mean = sum / line.size();
            if (mean < bestPx) {
                best = w;
                bestPx = mean;
            }
        }
        return best;
    }

    /** Errors of the Table 1 points of a track's lines, tagged at the truth's head, on frames {@code use}. */
    private static List<Double> pointErrors(CentreLineRecording rec, SkeletonSeries truth, boolean[] use) {
        List<Double> out = new ArrayList<>();
        CentreLineFrame first = rec.frames().stream().filter(c -> c.hasLine() && truth.frames().get(c.index()).ok())
                .findFirst().orElse(null);
        if (first == null) {
            return out;
        }
        Spine head = truth.frames().get(first.index()).spine();
        HeadTag tag = new HeadTag(first.index(), head.x(0), head.y(0), HeadTag.Source.MANUAL, 1);
        HeadTracker.Result tracked = new HeadTracker().track(rec.frames(), tag);
        SkeletonSeries analyzed = Skeletonizer.of(rec.withFrames(tracked.frames()).withHeadTag(tag),
                Segmentation.table1(BODY), Map.of());
        for (SkeletonFrame a : analyzed.frames()) {
            SkeletonFrame t = truth.frames().get(a.index());
            if (!a.ok() || !t.ok() || !use[a.index()]) {
                continue;
            }
            for (int i = 0; i < t.spine().size(); i++) {
                out.add(Math.hypot(t.spine().x(i) - a.spine().x(i), t.spine().y(i) - a.spine().y(i)));
            }
        }
        return out;
    }

    /** The least distance between two centre lines' points and segments, px. */
    private static double distance(Spine a, Spine b) {
        double d = Double.POSITIVE_INFINITY;
        for (int i = 0; i < a.size(); i++) {
            d = Math.min(d, PathDistance.nearest(a.x(i), a.y(i), b)[0]);
        }
        return d;
    }
}
