package org.wormsim.microscope;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.model.BodyState;

/**
 * How the microscope's field of view moves over a clip. {@link #FIXED}: centred once on the box the
 * worm covers over the whole clip. {@link #DRIFT}: that view moving slowly relative to the plate
 * ({@link PlateDrift}, 8 µm/s plus a 15 µm wobble). {@link #FOLLOW}: a tracking microscope keeping
 * the worm centred: each frame the view's centre moves {@value #FOLLOW_GAIN} of the way to the
 * centroid of the worm's skeleton points, so the worm stays near the image centre while the plate
 * texture slides under it.
 */
public enum Camera {
    FIXED, DRIFT, FOLLOW;

    /** Fraction of the distance to the worm's centroid the tracking view moves each frame. */
    static final double FOLLOW_GAIN = 0.5;

    /** The view of each frame; {@code base} is the fixed view centred on the whole clip. */
    List<TopDownView> views(List<BodyState> states, TopDownView base, long seed) {
        List<TopDownView> out = new ArrayList<>(states.size());
        PlateDrift drift = this == DRIFT ? PlateDrift.of(8, 15, seed) : PlateDrift.none();
        double cx = Double.NaN;
        double cy = Double.NaN;
        for (BodyState st : states) {
            if (this == FOLLOW) {
                double[] c = centroid(st);
                cx = Double.isNaN(cx) ? c[0] : cx + FOLLOW_GAIN * (c[0] - cx);
                cy = Double.isNaN(cy) ? c[1] : cy + FOLLOW_GAIN * (c[1] - cy);
                out.add(base.centredAt(cx, cy));
            } else {
                out.add(base.centredAt(base.centreXUm() + drift.dxUm(st.timeS()), base.centreYUm() + drift.dyUm(st.timeS())));
            }
        }
        return out;
    }

    private static double[] centroid(BodyState st) {
        double x = 0;
        double y = 0;
        int n = st.segmentCount() + 1;
        for (int i = 0; i < n; i++) {
            x += st.point(i, 0) / n;
            y += st.point(i, 1) / n;
        }
        return new double[] {x, y};
    }
}
