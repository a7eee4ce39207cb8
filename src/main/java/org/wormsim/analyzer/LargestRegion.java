package org.wormsim.analyzer;

import org.bytedeco.javacpp.IntPointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatExpr;
import org.bytedeco.opencv.opencv_core.Rect;
import org.wormsim.base.Box;

/**
 * Keeps only the largest 8-connected region of set (dark) pixels: the worm. OpenCV
 * {@code connectedComponents} labels the regions; each label's area and bounding box are counted
 * here in one pass over the labels (OpenCV's {@code connectedComponentsWithStats} also computes
 * every region's centroid, which costs several times the labelling on a worm's search window).
 * Labels come in scan order, so the winner is the region with the largest area, ties going to the
 * region met first.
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
        try (Mat labels = new Mat()) {
            int n = opencv_imgproc.connectedComponents(in, labels, 8, opencv_core.CV_32S);
            if (n <= 1) {
                return null;
            }
            int w = labels.cols();
            int h = labels.rows();
            int[] l = new int[w * h];
            try (IntPointer p = new IntPointer(labels.data())) {
                p.get(l);
            }
            int[] area = new int[n];
            int[] x0 = new int[n];
            int[] y0 = new int[n];
            int[] x1 = new int[n];
            int[] y1 = new int[n];
            java.util.Arrays.fill(x0, Integer.MAX_VALUE);
            java.util.Arrays.fill(y0, Integer.MAX_VALUE);
            java.util.Arrays.fill(x1, -1);
            java.util.Arrays.fill(y1, -1);
            for (int y = 0, i = 0; y < h; y++) {
                for (int x = 0; x < w; x++, i++) {
                    int k = l[i];
                    if (k != 0) {
                        area[k]++;
                        x0[k] = Math.min(x0[k], x);
                        x1[k] = Math.max(x1[k], x);
                        y0[k] = Math.min(y0[k], y);
                        y1[k] = y;
                    }
                }
            }
            int best = 0;
            for (int k = 1; k < n; k++) {
                if (area[k] > area[best]) {
                    best = k;
                }
            }
            Box box = new Box(x0[best], y0[best], x1[best] - x0[best] + 1, y1[best] - y0[best] + 1);
            try (Rect r = new Rect(box.x(), box.y(), box.w(), box.h()); Mat view = new Mat(labels, r);
                    MatExpr label = opencv_core.equals(view, best)) {
                return new Region(box, area[best], label.asMat());
            }
        }
    }
}
