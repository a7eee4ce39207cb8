package org.wormsim.analyzer;

import java.util.ArrayList;
import java.util.List;
import org.bytedeco.javacpp.indexer.IntIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Size;
import org.wormsim.base.Box;
import org.wormsim.video.MatImages;

/**
 * Where in a large field anything is darker than the field: the areas a plate's threshold has to
 * look at, so that its per-pixel work grows with the worms, not with the frame. The image is
 * averaged down by {@value #FACTOR} (OpenCV {@code resize}, {@code INTER_AREA}) and its background
 * map sampled at that size; a reduced pixel is dark when it lies {@code darkSigmas}·σ below its
 * level, as the threshold's dark term asks of a full-resolution neighbourhood (not σ/{@value
 * #FACTOR}: the agar's texture and the map's residual unevenness do not average out, and a worm
 * three pixels wide still darkens the blocks it crosses by most of its contrast). Each 8-connected group of
 * dark reduced pixels gives a box in the input's pixels, grown by {@code marginPx} (a worm's pale
 * rim, the threshold's 3×3 neighbourhoods and the opening), and boxes that meet are merged, so the
 * boxes returned are disjoint and do not touch. The full-resolution rule is then applied in each
 * box; a worm too faint to darken its blocks by that much is missed (its body would not pass the
 * full-resolution dark test either).
 */
final class DarkAreas {
    /** The reduction factor. */
    static final int FACTOR = 4;

    private final double darkSigmas;
    private final int marginPx;

    DarkAreas(double darkSigmas, int marginPx) {
        this.darkSigmas = darkSigmas;
        this.marginPx = marginPx;
    }

    /**
     * The disjoint boxes of a field to threshold, and the field's mean level ({@link
     * BackgroundMap#meanLevel}).
     */
    record Found(List<Box> areas, double meanLevel) {
    }

    /** The dark areas of {@code img} (8-bit) with its background map, noise σ (floored as the threshold floors it). */
    Found apply(Mat img, BackgroundMap background, double sigma) {
        int w = Math.max(1, img.cols() / FACTOR);
        int h = Math.max(1, img.rows() / FACTOR);
        List<Box> boxes = new ArrayList<>();
        double meanLevel;
        try (Size size = new Size(w, h); Mat small = new Mat(); Mat smallF = new Mat();
                Mat smallLevels = background.levelsReduced(size); Mat dark = new Mat(); Mat labels = new Mat()) {
            // a multiple of the factor: each reduced pixel is one block, and OpenCV takes its fast integer-scale path
            try (Rect blocks = new Rect(0, 0, Math.min(img.cols(), w * FACTOR), Math.min(img.rows(), h * FACTOR));
                    Mat whole = new Mat(img, blocks)) {
                opencv_imgproc.resize(whole, small, size, 0, 0, opencv_imgproc.INTER_AREA);
            }
            meanLevel = background.meanLevel(new Box(0, 0, img.cols(), img.rows()));
            small.convertTo(smallF, opencv_core.CV_32F, 1, darkSigmas * sigma);
            opencv_core.compare(smallF, smallLevels, dark, opencv_core.CMP_LT);
            int n = opencv_imgproc.connectedComponents(dark, labels, 8, opencv_core.CV_32S);
            int[] x0 = new int[n];
            int[] y0 = new int[n];
            int[] x1 = new int[n];
            int[] y1 = new int[n];
            java.util.Arrays.fill(x0, Integer.MAX_VALUE);
            java.util.Arrays.fill(y0, Integer.MAX_VALUE);
            try (IntIndexer l = labels.createIndexer()) {
                int[] xy = MatImages.setPixels(dark);
                for (int i = 0; i < xy.length; i += 2) {
                    int k = l.get(xy[i + 1], xy[i]);
                    x0[k] = Math.min(x0[k], xy[i]);
                    y0[k] = Math.min(y0[k], xy[i + 1]);
                    x1[k] = Math.max(x1[k], xy[i] + 1);
                    y1[k] = Math.max(y1[k], xy[i + 1] + 1);
                }
            }
            double sx = (double) img.cols() / w;
            double sy = (double) img.rows() / h;
            for (int k = 1; k < n; k++) {
                boxes.add(clip((int) Math.floor(x0[k] * sx) - marginPx, (int) Math.floor(y0[k] * sy) - marginPx,
                        (int) Math.ceil(x1[k] * sx) + marginPx, (int) Math.ceil(y1[k] * sy) + marginPx, img.cols(),
                        img.rows()));
            }
        }
        return new Found(merged(boxes), meanLevel);
    }

    private static Box clip(int x0, int y0, int x1, int y1, int w, int h) {
        int a = Math.max(0, x0);
        int b = Math.max(0, y0);
        return new Box(a, b, Math.min(w, x1) - a, Math.min(h, y1) - b);
    }

    /**
     * Boxes that meet or touch merged into their union until none do; in order of their first box.
     * The result does not depend on the order of the merges (a union meets whatever its parts met,
     * so any order ends in the same groups), so each sweep merges every later box that meets a box
     * into it and the sweeps go on until one merges nothing.
     */
    static List<Box> merged(List<Box> in) {
        int n = in.size();
        Box[] box = in.toArray(new Box[0]);
        boolean[] gone = new boolean[n];
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int i = 0; i < n; i++) {
                if (gone[i]) {
                    continue;
                }
                for (int j = i + 1; j < n; j++) {
                    if (!gone[j] && box[i].meets(box[j], 1)) {
                        Box a = box[i];
                        Box b = box[j];
                        int x = Math.min(a.x(), b.x());
                        int y = Math.min(a.y(), b.y());
                        box[i] = new Box(x, y, Math.max(a.right(), b.right()) - x, Math.max(a.bottom(), b.bottom()) - y);
                        gone[j] = true;
                        changed = true;
                    }
                }
            }
        }
        List<Box> out = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            if (!gone[i]) {
                out.add(box[i]);
            }
        }
        return out;
    }
}
