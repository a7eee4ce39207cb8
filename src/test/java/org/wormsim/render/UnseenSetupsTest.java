package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.analyzer.PathDistance;
import org.wormsim.skeleton.BodyFrame;
import org.wormsim.skeleton.BodyRecording;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * The camera setups the analyzer was not built with, rendered with ground truth and analysed end to
 * end by {@code wormsim analyze} at its defaults: a worm with a light core inside a dark rim, a halo
 * and strongly uneven light; a worm 5 px wide; a tracking camera keeping the worm centred while the
 * plate slides. In each, at least 96 % of the frames with the whole worm in view give a centre line
 * whose truth points lie a median ≤ 2 px from it, whose length is within 15 % of the truth's and
 * whose two ends are each ≤ 2 px from the true tips (the limits of docs/ANALYZER.md, "Unseen setups":
 * 2 px is the round trip's tip limit, 15 % the reference clips' length limit).
 */
class UnseenSetupsTest {
    static final double MAX_MEDIAN_PX = 2;
    static final double MAX_LENGTH_ERROR = 0.15;
    static final double MAX_TIP_PX = 2;
    static final double MIN_GOOD_FRACTION = 0.96;

    /** How a clip's frames compare with the truth. */
    record Agreement(int good, int frames, double medianPointPx, double medianTipPx, double worstTipPx, String statuses) {
        double fraction() {
            return frames == 0 ? 0 : good / (double) frames;
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%d of %d frames good (%.1f %%), median point error %.2f px, median tip error"
                    + " %.2f px, worst tip %.2f px; %s", good, frames, 100 * fraction(), medianPointPx, medianTipPx,
                    worstTipPx, statuses);
        }
    }

    /** Compares each frame the truth has the whole worm in with the analysed path of the same frame. */
    static Agreement agreement(SkeletonSeries truth, BodyRecording rec) {
        int good = 0;
        int frames = 0;
        List<Double> points = new ArrayList<>();
        List<Double> tips = new ArrayList<>();
        java.util.Map<String, Integer> statuses = new java.util.TreeMap<>();
        for (BodyFrame f : rec.frames()) {
            statuses.merge(f.status().name().toLowerCase(Locale.ROOT), 1, Integer::sum);
        }
        for (int k = 0; k < truth.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            if (!t.ok()) {
                continue;
            }
            frames++;
            BodyFrame a = rec.frames().get(k);
            if (!a.ok()) {
                continue;
            }
            Spine ts = t.spine();
            Spine p = a.pathPx();
            int last = ts.size() - 1;
            double keep = Math.hypot(p.x(0) - ts.x(0), p.y(0) - ts.y(0))
                    + Math.hypot(p.x(p.size() - 1) - ts.x(last), p.y(p.size() - 1) - ts.y(last));
            double swap = Math.hypot(p.x(0) - ts.x(last), p.y(0) - ts.y(last))
                    + Math.hypot(p.x(p.size() - 1) - ts.x(0), p.y(p.size() - 1) - ts.y(0));
            if (swap < keep) {
                p = p.reversed();
            }
            double[] d = new double[ts.size()];
            for (int i = 0; i < d.length; i++) {
                d[i] = PathDistance.nearest(ts.x(i), ts.y(i), p)[0];
                points.add(d[i]);
            }
            Arrays.sort(d);
            double head = Math.hypot(p.x(0) - ts.x(0), p.y(0) - ts.y(0));
            double tail = Math.hypot(p.x(p.size() - 1) - ts.x(last), p.y(p.size() - 1) - ts.y(last));
            tips.add(head);
            tips.add(tail);
            if (d[d.length / 2] <= MAX_MEDIAN_PX && Math.abs(p.length() / ts.length() - 1) <= MAX_LENGTH_ERROR
                    && head <= MAX_TIP_PX && tail <= MAX_TIP_PX) {
                good++;
            }
        }
        return new Agreement(good, frames, median(points), median(tips),
                tips.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN), "statuses " + statuses);
    }

    private static double median(List<Double> v) {
        double[] a = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return a.length == 0 ? Double.NaN : a[a.length / 2];
    }

    private static Agreement run(MicroscopeClip.Settings s, Path dir, String name) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        Path clip = dir.resolve(name + ".avi");
        SkeletonSeries truth = SyntheticClips.render(s, clip);
        Agreement r = agreement(truth, SyntheticClips.analyze(clip, dir.resolve("out"), s.fps()));
        System.out.println(name + ": " + r);
        assertTrue(r.frames() >= 0.9 * truth.frames().size(), name + ": too few frames with the whole worm: " + r);
        assertTrue(r.fraction() >= MIN_GOOD_FRACTION, name + ": " + r);
        return r;
    }

    @Test
    void aWormWithALightCoreInsideADarkRimIsFilledNotTakenForALoop(@TempDir Path dir) throws Exception {
        run(new MicroscopeClip.Settings(6, 5, 640, 480, 4, Camera.FIXED, 3, new Appearance(0.6, 0.75, 8, 0.92, 0.35, 0.3)),
                dir, "light-core");
    }

    @Test
    void aWormFivePixelsWideKeepsItsTipsOnTheBodyAxis(@TempDir Path dir) throws Exception {
        run(new MicroscopeClip.Settings(8, 5, 192, 144, 16, Camera.FIXED, 5, Appearance.standard()), dir, "five-px");
    }

    @Test
    void aTrackingCameraWithTheWormCentredGivesTheSameCentreLines(@TempDir Path dir) throws Exception {
        run(new MicroscopeClip.Settings(8, 5, 640, 480, 4, Camera.FOLLOW, 7, Appearance.standard()), dir, "follow");
    }
}
