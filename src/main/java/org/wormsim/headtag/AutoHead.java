package org.wormsim.headtag;

import java.util.Map;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.skeleton.BodyFrame;
import org.wormsim.skeleton.BodyRecording;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.Skeletonizer;

/**
 * Chooses the head end from motion, for clips of forward crawling (SPEC §7, {@code tag --auto}).
 * <ol>
 * <li>Take the first frame with a path; call its first point the provisional head and orient the
 *     whole clip from it with {@link HeadTracker}, so every frame is oriented consistently, up to
 *     one global flip.</li>
 * <li>Measure the provisionally oriented clip (uniform 24 pieces) with {@link FeatureExtractor}.
 *     Two cues say whether the provisional head is the head:
 *     <ul>
 *     <li>the body wave runs head → tail in forward crawling: W = d · fit, with d the wave
 *         direction (+1 head → tail) and fit the fraction of mid-body bend variance the wave
 *         explains. It does not depend on the frame of reference, so it still works when the
 *         camera follows the worm or the crop moves with it;</li>
 *     <li>the head end leads: M = mean(forward velocity) / mean(speed) ∈ [−1, 1], the share of
 *         centroid motion toward the provisional head. It is meaningless when the camera moves,
 *         so it weighs less.</li>
 *     </ul></li>
 * <li>S = W + {@value #MOTION_WEIGHT} · M. The provisional head is kept when S ≥ 0, else the
 *     other end is the head. Confidence = min(1, 2|S|): 1 for a clear wave (fit ≥ 0.5) that
 *     motion does not contradict, near 0 when the cues cancel or there is no wave.</li>
 * </ol>
 */
public final class AutoHead {
    static final double MOTION_WEIGHT = 0.25;

    /**
     * The chosen head and the evidence for it.
     *
     * @param tag an {@link HeadTag.Source#AUTO} tag on the first frame with a path
     * @param waveCue W
     * @param motionCue M
     */
    public record Choice(HeadTag tag, double waveCue, double motionCue) {
    }

    private AutoHead() {
    }

    /** The head of {@code rec}, or null when no frame has a path. */
    public static Choice choose(BodyRecording rec) {
        BodyFrame first = rec.frames().stream().filter(BodyFrame::ok).findFirst().orElse(null);
        if (first == null) {
            return null;
        }
        var p = first.pathPx();
        HeadTag provisional = new HeadTag(first.index(), p.x(0), p.y(0), HeadTag.Source.AUTO, 0);
        HeadTracker.Result tracked = new HeadTracker().track(rec.frames(), provisional);
        BodyRecording oriented = new BodyRecording(rec.source(), rec.frameWidthPx(), rec.frameHeightPx(), rec.roi(),
                rec.fps(), Double.NaN, Map.of(), tracked.frames(), null);
        ClipFeatures f = FeatureExtractor.extract(Skeletonizer.of(oriented, Segmentation.uniform(24), Map.of()));
        double w = f.waveDirection() * (Double.isFinite(f.waveFit()) ? f.waveFit() : 0);
        double m = f.meanForwardSpeedUmPerS() / f.meanSpeedUmPerS();
        if (!Double.isFinite(m)) {
            m = 0;
        }
        double s = w + MOTION_WEIGHT * m;
        int last = p.size() - 1;
        double conf = Math.min(1, 2 * Math.abs(s));
        HeadTag tag = s >= 0 ? new HeadTag(first.index(), p.x(0), p.y(0), HeadTag.Source.AUTO, conf)
                : new HeadTag(first.index(), p.x(last), p.y(last), HeadTag.Source.AUTO, conf);
        return new Choice(tag, w, m);
    }
}
