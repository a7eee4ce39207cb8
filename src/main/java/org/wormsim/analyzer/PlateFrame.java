package org.wormsim.analyzer;

import java.util.List;
import org.bytedeco.javacpp.PointerScope;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.wormsim.base.Box;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.video.MatImages;

/**
 * A frame of a plate ({@link FrameAnalyzer#plate}): its worm-like regions and the native memory
 * they and the analyses of its worms take; closing it releases all of that and the prepared frame.
 */
public final class PlateFrame implements AutoCloseable {
    private final Mat image;
    private final BackgroundMap background;
    private final FrameAnalyzer.Prepared prepared;
    private final PointerScope scope;
    private final List<WormRegions.Region> regions;

    PlateFrame(Mat image, BackgroundMap background, FrameAnalyzer.Prepared prepared, PointerScope scope,
            List<WormRegions.Region> regions) {
        this.image = image;
        this.background = background;
        this.prepared = prepared;
        this.scope = scope;
        this.regions = regions;
    }

    /** The worm-like regions, in scan order, in ROI px. */
    public List<WormRegions.Region> regions() {
        return regions;
    }

    /** The verdict of the worms touching in region {@code i}: {@code touching}, with that region's mask. */
    public FrameAnalysis touching(int i) {
        WormRegions.Region r = regions.get(i);
        return new FrameAnalysis(FrameStatus.TOUCHING, r.box(), MatImages.binary(r.mask()), null);
    }

    Mat image() {
        return image;
    }

    BackgroundMap background() {
        return background;
    }

    /**
     * Whether {@code mask} (8-bit, nonzero set, covering {@code box} in ROI px) shares pixels with
     * region {@code i} and with no other region.
     */
    boolean liesOnlyOn(int i, Box box, Mat mask) {
        for (int k = 0; k < regions.size(); k++) {
            boolean shares = sharesPixels(box, mask, regions.get(k));
            if (shares != (k == i)) {
                return false;
            }
        }
        return true;
    }

    private static boolean sharesPixels(Box box, Mat mask, WormRegions.Region r) {
        Box q = r.box();
        int x = Math.max(box.x(), q.x());
        int y = Math.max(box.y(), q.y());
        int w = Math.min(box.right(), q.right()) - x;
        int h = Math.min(box.bottom(), q.bottom()) - y;
        if (w <= 0 || h <= 0) {
            return false;
        }
        try (Mat a = new Mat(mask, new Rect(x - box.x(), y - box.y(), w, h));
                Mat b = new Mat(r.mask(), new Rect(x - q.x(), y - q.y(), w, h)); Mat both = new Mat()) {
            opencv_core.bitwise_and(a, b, both);
            return opencv_core.countNonZero(both) > 0;
        }
    }

    @Override
    public void close() {
        try (prepared; scope) {
            regions.forEach(WormRegions.Region::close);
        }
    }
}
