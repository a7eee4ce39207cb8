package org.wormsim.analyzer;

import org.bytedeco.javacpp.indexer.IntIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatExpr;
import org.bytedeco.opencv.opencv_core.Rect;

/**
 * Keeps only the largest 8-connected region of set (dark) pixels: the worm. OpenCV
 * {@code connectedComponentsWithStats} labels the regions; labels come in scan order, so the
 * winner is picked by the area in the statistics, ties going to the region met first.
 */
public final class LargestRegion {
    /**
     * The largest region.
     *
     * @param box its bounding box in the input's coordinates
     * @param area its pixel count
     * @param mask its pixels within {@code box}, 8-bit 0/255 (other regions cleared); closed with the region
     */
    public record Region(Box box, int area, Mat mask) implements AutoCloseable {
        @Override
        public void close() {
            mask.close();
        }
    }

    /** The largest region of {@code in} (8-bit, nonzero set), or null when nothing is set. */
    public Region apply(Mat in) {
        try (Mat labels = new Mat(); Mat stats = new Mat(); Mat centroids = new Mat()) {
            int n = opencv_imgproc.connectedComponentsWithStats(in, labels, stats, centroids, 8, opencv_core.CV_32S);
            int best = 0;
            int bestArea = 0;
            Box box = null;
            try (IntIndexer s = stats.createIndexer()) {
                for (int i = 1; i < n; i++) {
                    int area = s.get(i, opencv_imgproc.CC_STAT_AREA);
                    if (area > bestArea) {
                        best = i;
                        bestArea = area;
                        box = new Box(s.get(i, opencv_imgproc.CC_STAT_LEFT), s.get(i, opencv_imgproc.CC_STAT_TOP),
                                s.get(i, opencv_imgproc.CC_STAT_WIDTH), s.get(i, opencv_imgproc.CC_STAT_HEIGHT));
                    }
                }
            }
            if (best == 0) {
                return null;
            }
            try (Rect r = new Rect(box.x(), box.y(), box.w(), box.h()); Mat view = new Mat(labels, r);
                    MatExpr label = opencv_core.equals(view, best)) {
                return new Region(box, bestArea, label.asMat());
            }
        }
    }
}
