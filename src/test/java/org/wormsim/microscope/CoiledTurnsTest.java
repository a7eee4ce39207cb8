package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.headtag.ManualHead;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;

/**
 * The pose fit on rendered omega and delta turns (the Broekmans worm's real turn postures, {@link
 * TurnClips}), at body widths of 5–25 px and in every look, against the clips' true centre lines.
 * Asserted: every frame the skeleton path cannot resolve comes out coiled or unresolved, never
 * left loop or too_short; a fitted line is never drawn off the worm; and no coiled frame has its
 * head on the tail's side (a line nearer the truth turned round than as it is) where the worm
 * entered the coil from an ok frame: the end that leaves a coil is the end that entered. A clip
 * that starts coiled has no end that entered; its coiled frames before the first ok frame are
 * counted and printed apart. The head is tagged as a user tags it. Measured and
 * printed (docs/VALIDATION.md §7, "Coils"), met on some clips only: the goals of at most 5 %
 * unresolved, a median point error of 2 px and tips of 3 px.
 */
class CoiledTurnsTest {
    private static final Body BODY = ModelConfigs.defaults().body();
    /** A tip this far from the truth's is printed by frame: where the fit takes the wrong branch. */
    private static final double FAR_TIP_PX = 10;

    static Stream<Arguments> clips() {
        List<Arguments> a = new ArrayList<>();
        for (TurnClips.Turn t : TurnClips.Turn.values()) {
            for (double w : new double[] {5, 12, 25}) {
                a.add(Arguments.of(t, w, TurnClips.Look.STANDARD));
            }
            for (TurnClips.Look look : new TurnClips.Look[] {TurnClips.Look.LIGHT_CORE, TurnClips.Look.HALO,
                TurnClips.Look.UNEVEN_LIGHT}) {
                a.add(Arguments.of(t, 12.0, look));
            }
        }
        return a.stream();
    }

    @ParameterizedTest(name = "{0} {1} px {2}")
    @MethodSource("clips")
    void everyTurnFrameTheSkeletonPathLeavesIsFittedCoiledOrUnresolved(TurnClips.Turn turn, double widthPx, TurnClips.Look look,
            @TempDir Path dir) throws Exception {
        TurnClips.Clip clip = TurnClips.render(dir, turn, widthPx, look);
        SkeletonSeries truth = clip.truth();
        CentreLineRecording rec = SyntheticClips.analyze(clip.video(), dir.resolve("analysis"), TurnClips.FPS);
        HeadTag tag = userTag(rec, truth);
        HeadTracker.Result tracked = new HeadTracker().track(rec.frames(), tag);
        SkeletonSeries ours = Skeletonizer.of(new CentreLineRecording(rec.source(), rec.frameWidthPx(), rec.frameHeightPx(),
                rec.roi(), rec.fps(), rec.umPerPx(), rec.provenance(), tracked.frames(), tag), Segmentation.table1(BODY), Map.of());

        int fitted = 0;
        int unresolved = 0;
        int unfitted = 0;
        for (CentreLineFrame f : rec.frames()) {
            fitted += f.status().fitted() ? 1 : 0;
            unresolved += f.status() == FrameStatus.UNRESOLVED ? 1 : 0;
            unfitted += f.status() == FrameStatus.LOOP || f.status() == FrameStatus.TOO_SHORT ? 1 : 0;
        }
        List<Double> points = new ArrayList<>();
        List<Double> tips = new ArrayList<>();
        List<Double> coiledPoints = new ArrayList<>();
        List<Double> coiledTips = new ArrayList<>();
        List<String> farTips = new ArrayList<>();
        int coiledSwapped = 0;
        int startSwapped = 0;
        boolean entered = false;
        int swapped = 0;
        int lines = 0;
        for (int k = 0; k < truth.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            SkeletonFrame o = ours.frames().get(k);
            entered |= rec.frames().get(k).ok();
            if (!t.hasLine() || !o.hasLine()) {
                continue;
            }
            lines++;
            boolean coiled = rec.frames().get(k).status() == FrameStatus.COILED;
            int last = t.spine().size() - 1;
            double same = 0;
            double turned = 0;
            for (int i = 0; i <= last; i++) {
                double e = Math.hypot(t.spine().x(i) - o.spine().x(i), t.spine().y(i) - o.spine().y(i));
                (i == 0 || i == last ? tips : points).add(e);
                if (coiled) {
                    (i == 0 || i == last ? coiledTips : coiledPoints).add(e);
                }
                same += e;
                turned += Math.hypot(t.spine().x(last - i) - o.spine().x(i), t.spine().y(last - i) - o.spine().y(i));
                if (coiled && (i == 0 || i == last) && e > FAR_TIP_PX) {
                    farTips.add(String.format(Locale.ROOT, "%d %s %.0f", k, i == 0 ? "head" : "tail", e));
                }
            }
            // the whole line against the truth in both orders: in a closed coil the two tips lie close together
            boolean swap = turned < same;
            swapped += swap ? 1 : 0;
            coiledSwapped += swap && coiled && entered ? 1 : 0;
            startSwapped += swap && coiled && !entered ? 1 : 0;
        }
        double median = median(points);
        double tip = median(tips);
        System.out.printf(Locale.ROOT, "%s %.0f px %s: %d frames, %d fitted (%d unresolved), %d with a line; median %.2f px,"
                + " tips %.2f px, %d head swaps; coiled frames alone: median %.2f px, tips %.2f px, %d head swaps"
                + " (%d of them before the first ok frame)%n", turn, widthPx, look, rec.frames().size(), fitted, unresolved,
                lines, median, tip, swapped, median(coiledPoints), median(coiledTips), coiledSwapped + startSwapped,
                startSwapped);
        System.out.println("  coiled frames with a tip beyond " + FAR_TIP_PX + " px (frame, end, px): " + farTips);
        assertEquals(0, unfitted, "frames left loop or too_short");
        assertEquals(List.of(), rec.frames().stream().filter(f -> f.status() == FrameStatus.TOUCHING)
                .map(CentreLineFrame::index).toList(), "frames of the clip's one worm taken as touching another");
        assertTrue(fitted > 0, "the turn's frames went through the pose fit");
        assertEquals(0, coiledSwapped, "coiled frames after an ok one with the head on the tail's side");
        double limit = SyntheticClips.defaults().coils().maxResidual();
        for (CentreLineFrame f : rec.frames()) {
            assertTrue(!f.status().fitted() || (f.residual() <= limit) == (f.status() != FrameStatus.UNRESOLVED),
                    "frame " + f.index() + " (" + f.status() + "): residual " + f.residual() + " against the limit " + limit);
        }
    }

    /**
     * The tag a user gives: a click on the true head of the first ok frame where it is clearly at
     * one end of the path (`tag` refuses others with a message naming the ends, and the user picks
     * another frame).
     */
    private static HeadTag userTag(CentreLineRecording rec, SkeletonSeries truth) {
        for (int k = 0; k < rec.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            if (rec.frames().get(k).ok() && t.hasLine()) {
                try {
                    return ManualHead.at(rec.frames().get(k), t.spine().x(0), t.spine().y(0));
                } catch (IllegalArgumentException notAtAnEnd) {
                    continue;
                }
            }
        }
        throw new AssertionError("no frame to tag");
    }

    private static double median(List<Double> v) {
        double[] s = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return s.length == 0 ? Double.NaN : s[s.length / 2];
    }
}
