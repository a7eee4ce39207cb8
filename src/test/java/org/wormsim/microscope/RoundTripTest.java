package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.render.GlAssumptions;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;

/**
 * Round trip: a clip of the planar engine's worm, rendered at {@code wormsim render}'s defaults
 * (1024×768, 4 µm/px, 5 frames/s, H.264), analysed by {@code wormsim analyze}, head-tagged where the
 * truth's head is in the first frame (as a user would click) and cut into Table 1 points, recovers
 * the ground truth written beside the clip: every point's median error ≤ 1.5 px and both tips'
 * ≤ 2 px, centroid speed within 5%, and the mean |bend| of every joint within max(3°, δ/l₁ + δ/l₂)
 * rad, l₁, l₂ the joint's two segments in px and δ = 0.25 px the centre line's sub-pixel step (a
 * bend between two 2.5-px segments cannot be measured to 3°). Figures: docs/VALIDATION.md §7.
 */
class RoundTripTest {
    private final Body body = ModelConfigs.defaults().body();

    /** What a round trip measured. */
    record Errors(double medianPointErrorPx, double truthSpeed, double analyzedSpeed, double[] pointMedianPx,
            double[] bendErrorDeg, int frames) {
    }

    /** Sub-pixel step of the analyzer's centre line, px: the precision a bend is measured with. */
    static final double DELTA_PX = 0.25;

    /** The bend tolerance of joint j (1-based), degrees. */
    static double bendToleranceDeg(Body body, int j, double umPerPx) {
        double l1 = body.segment(j - 1).lengthUm() / umPerPx;
        double l2 = body.segment(j).lengthUm() / umPerPx;
        return Math.max(3, Math.toDegrees(DELTA_PX / l1 + DELTA_PX / l2));
    }

    static Errors roundTrip(Body body, MicroscopeClip.Settings s, Path dir) throws Exception {
        Path clip = dir.resolve("clip.mp4");
        SkeletonSeries truth = SyntheticClips.render(s, clip);
        CentreLineRecording rec = SyntheticClips.analyze(clip, dir.resolve("analysis"), s.fps());
        SkeletonFrame first = truth.frames().get(0);
        HeadTag tag = new HeadTag(0, first.spine().x(0), first.spine().y(0), HeadTag.Source.MANUAL, 1);
        HeadTracker.Result tracked = new HeadTracker().track(rec.frames(), tag);
        CentreLineRecording oriented = new CentreLineRecording(rec.source(), rec.frameWidthPx(), rec.frameHeightPx(), rec.roi(),
                rec.fps(), rec.umPerPx(), rec.provenance(), tracked.frames(), tag);
        SkeletonSeries analyzed = Skeletonizer.of(oriented, Segmentation.table1(body), Map.of());
        List<Double> errors = new ArrayList<>();
        int both = 0;
        for (int k = 0; k < truth.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            SkeletonFrame a = analyzed.frames().get(k);
            if (!t.ok() || !a.ok()) {
                continue;
            }
            both++;
            for (int i = 0; i < t.spine().size(); i++) {
                errors.add(Math.hypot(t.spine().x(i) - a.spine().x(i), t.spine().y(i) - a.spine().y(i)));
            }
        }
        double[] e = errors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        ClipFeatures ft = FeatureExtractor.extract(truth);
        ClipFeatures fa = FeatureExtractor.extract(analyzed);
        double[] bend = new double[ft.jointCount()];
        StringBuilder perJoint = new StringBuilder("mean |bend| truth/analyzed, deg:");
        for (int j = 1; j <= ft.jointCount(); j++) {
            bend[j - 1] = Math.toDegrees(fa.meanAbsBendRad(j) - ft.meanAbsBendRad(j));
            perJoint.append(String.format(Locale.ROOT, " J%d %.1f/%.1f", j, Math.toDegrees(ft.meanAbsBendRad(j)),
                    Math.toDegrees(fa.meanAbsBendRad(j))));
        }
        System.out.println(perJoint);
        StringBuilder perPoint = new StringBuilder("median error per point, px:");
        int pts = truth.points();
        double[] pointMedian = new double[pts];
        for (int i = 0; i < pts; i++) {
            List<Double> ei = new ArrayList<>();
            for (int q = i; q < errors.size(); q += pts) {
                ei.add(errors.get(q));
            }
            double[] x = ei.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            pointMedian[i] = x.length == 0 ? Double.NaN : x[x.length / 2];
            perPoint.append(String.format(Locale.ROOT, " %.2f", pointMedian[i]));
        }
        System.out.println(perPoint);
        return new Errors(e.length == 0 ? Double.NaN : e[e.length / 2], ft.meanSpeedUmPerS(), fa.meanSpeedUmPerS(),
                pointMedian, bend, both);
    }

    @Test
    void analyzerRecoversTheGroundTruthOfAClipRenderedAtTheDefaults(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        var s = new MicroscopeClip.Settings(8.0, 5, 1024, 768, 4.0, Camera.FIXED, 11, Appearance.standard());
        Errors r = roundTrip(body, s, dir);
        System.out.println(String.format(Locale.ROOT, "round trip: median %.2f px, speed %.2f vs %.2f, %d frames",
                r.medianPointErrorPx(), r.truthSpeed(), r.analyzedSpeed(), r.frames()));
        assertTrue(r.frames() >= 28, "frames analysed in both: " + r.frames());
        double[] p = r.pointMedianPx();
        for (int i = 0; i < p.length; i++) {
            double limit = i == 0 || i == p.length - 1 ? 2.0 : 1.5;
            assertTrue(p[i] <= limit, "point " + i + " median error " + p[i] + " px > " + limit);
        }
        assertEquals(r.truthSpeed(), r.analyzedSpeed(), 0.05 * r.truthSpeed(), "centroid speed");
        for (int j = 1; j <= r.bendErrorDeg().length; j++) {
            double tol = bendToleranceDeg(body, j, s.umPerPx());
            assertTrue(Math.abs(r.bendErrorDeg()[j - 1]) <= tol, "J" + j + " mean |bend| off by "
                    + r.bendErrorDeg()[j - 1] + " deg > " + tol);
        }
    }
}
