package org.wormsim.features;

import java.util.List;
import java.util.Locale;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * How a clip's features are measured: with which motion-state thresholds, and over the whole clip
 * or over its forward stretches only (those of at least {@code minForwardS} seconds).
 *
 * @param thresholds the motion-state thresholds
 * @param forwardOnly whether clip features are measured over forward stretches only
 * @param minForwardS the shortest forward stretch used, s &gt; 0
 */
public record Measurement(MotionThresholds thresholds, boolean forwardOnly, double minForwardS) {
    public Measurement {
        if (thresholds == null) {
            throw new IllegalArgumentException("thresholds missing");
        }
        if (!(minForwardS > 0)) {
            throw new IllegalArgumentException("the shortest forward stretch must be > 0 s, got " + minForwardS);
        }
    }

    /** The clip's features as asked: the whole clip, or its forward stretches (features null when it has none). */
    public FeatureExtractor.Stretches measure(SkeletonSeries s) {
        return measure(s, forwardOnly ? null : FeatureExtractor.extract(s, thresholds));
    }

    /**
     * As {@link #measure(SkeletonSeries)}, given {@code whole}, the whole clip's features with these
     * thresholds (a caller that has them already), so they are not extracted twice.
     */
    public FeatureExtractor.Stretches measure(SkeletonSeries s, ClipFeatures whole) {
        if (forwardOnly) {
            return FeatureExtractor.forwardStretches(s, thresholds, minForwardS);
        }
        return new FeatureExtractor.Stretches(whole, List.of(), whole.durationS());
    }

    /** What a forward-only measurement covered, e.g. {@code 2 forward stretches, 9.5 s}. */
    public static String describe(FeatureExtractor.Stretches m) {
        int n = m.stretches().size();
        return String.format(Locale.ROOT, "%d forward stretch%s, %.1f s", n, n == 1 ? "" : "es", m.seconds());
    }
}
