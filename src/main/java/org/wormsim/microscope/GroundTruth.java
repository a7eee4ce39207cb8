package org.wormsim.microscope;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.wormsim.model.BodyState;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Skeleton series of simulated frames: the N+1 skeleton points projected on the agar, in µm, or in
 * the pixel frame of a rendered clip (x right, y down, pixel centres at integers). In pixels, a
 * frame whose body comes within {@code marginPx} of the image border is marked
 * {@code touches_border}, as the analyzer would.
 */
public final class GroundTruth {
    private final List<SkeletonFrame> frames = new ArrayList<>();

    /** Adds frame {@code index} in µm. */
    public void addMicrometres(int index, BodyState s) {
        frames.add(SkeletonFrame.ok(index, s.timeS(), Spine.of(s.planarPointsUm())));
    }

    /** Adds frame {@code index} as seen through {@code view}, in pixels. */
    public void addPixels(int index, BodyState s, TopDownView view, double marginPx) {
        int m = s.segmentCount() + 1;
        double[] xy = new double[2 * m];
        boolean inside = true;
        for (int i = 0; i < m; i++) {
            double x = view.pixelX(s.point(i, 0));
            double y = view.pixelY(s.point(i, 1));
            xy[2 * i] = x;
            xy[2 * i + 1] = y;
            inside &= x >= marginPx && y >= marginPx && x <= view.width() - 1 - marginPx
                    && y <= view.height() - 1 - marginPx;
        }
        frames.add(inside ? SkeletonFrame.ok(index, s.timeS(), Spine.of(xy))
                : new SkeletonFrame(index, s.timeS(), FrameStatus.TOUCHES_BORDER, null));
    }

    /** The frames so far as a series with Table 1 segmentation. */
    public SkeletonSeries series(LengthUnit unit, int points, double fps, Map<String, String> provenance) {
        return new SkeletonSeries(unit, points, fps, "table1", provenance, frames);
    }
}
