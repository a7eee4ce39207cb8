package org.wormsim.experiment;

import org.wormsim.features.ClipFeatures;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * A variant's measured gait (the feature code of docs/FEATURES.md over the frames after the
 * warm-up), or why its run failed.
 *
 * @param variant what was run
 * @param features its features, null when the run failed
 * @param measured the frames its features were measured on (µm), null when the run failed
 * @param failure the failure message, or null
 */
public record Outcome(Variant variant, ClipFeatures features, SkeletonSeries measured, String failure) {
    public boolean ok() {
        return features != null;
    }

    /** Mean over joints {@code from} … {@code to} (1-based, inclusive) of the mean |bend|, rad. */
    public double meanAbsBend(int from, int to) {
        return features.meanAbsBendRad(from, to);
    }

    /** Mean |bend| of the tail joints 19–24 over that of the mid-body joints 4–10. */
    public double tailToMidBend() {
        return meanAbsBend(19, 24) / meanAbsBend(4, 10);
    }
}
