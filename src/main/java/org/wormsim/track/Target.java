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

    /** The box it was last placed with, px. */
    Box box();

    /** Its last centroid, px. */
    double xPx();

    double yPx();

    /** Its smoothed velocity, px a frame. */
    double vxPxPerFrame();

    double vyPxPerFrame();

    default double predictedXPx(int frame) {
        return xPx() + vxPxPerFrame() * coastFrames(frame);
    }

    default double predictedYPx(int frame) {
        return yPx() + vyPxPerFrame() * coastFrames(frame);
    }

    default Box predictedBox(int frame) {
        int e = coastFrames(frame);
        return box().shifted((int) Math.round(vxPxPerFrame() * e), (int) Math.round(vyPxPerFrame() * e));
    }

    /** The area a detection of it should have, px. */
    double expectedAreaPx();
}
