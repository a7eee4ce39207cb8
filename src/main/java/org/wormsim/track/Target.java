package org.wormsim.track;

import org.wormsim.base.Box;

/**
 * What a frame's detections are linked to: a worm alone ({@link TrackState}) or a touching group
 * followed as one blob ({@link Group}), each predicting its box and centroid by a constant-velocity
 * model.
 */
interface Target {
    /** The last frame it was placed in. */
    int lastFrame();

    /** Frames its prediction extrapolates over to reach {@code frame}, ≥ 1. */
    int coastFrames(int frame);

    double predictedXPx(int frame);

    double predictedYPx(int frame);

    Box predictedBox(int frame);

    /** The area a detection of it should have, px. */
    double expectedAreaPx();
}
