package org.wormsim.analyzer;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.Arrays;
import java.util.List;
import org.bytedeco.javacpp.indexer.IntIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.MatExpr;
import org.bytedeco.opencv.opencv_core.Rect;
import org.wormsim.base.Bounds;
import org.wormsim.base.Box;
import org.wormsim.base.ConfigException;
import org.wormsim.video.MatImages;

/**
 * The candidate worm regions of a thresholded field, for plates of several worms: the
 * 8-connected regions (OpenCV {@code connectedComponents}) whose area lies in the settings' range
 * and which are not much smaller than a worm (the worms' typical area, as the caller knows it from
 * earlier frames, or else the field's largest worm-shaped region); each says whether
 * it is worm-shaped, its elongation saying ribbon rather than speck (a tracked worm curled into a
 * tight blob may lose that shape for a while, so the others are kept to continue a track, not to
 * start one). Area, bounding box, centroid and boundary length of every label are
 * counted here in one pass over the set pixels ({@code findNonZero}, in scan order), so the cost
 * beyond labelling grows with the worms' pixels, not with the frame (OpenCV's {@code
 * connectedComponentsWithStats} visits every pixel). The elongation is
 * B²/(4A) for a region of area A with B boundary pixels (set pixels with a 4-neighbour outside the
 * region): about L/w for a ribbon of length L and width w, whatever its shape (a worm lying in a
 * coil is still a ribbon), and at most π for a disc (a digital disc has fewer boundary pixels
 * than its perimeter: about 2 to 3), so a threshold of 4 keeps worms from a few px wide up and
 * drops round specks and debris. Regions come in scan order of their first pixel.
 */
public final class WormRegions {
    /**
     * @param minAreaPx smallest worm region, px
     * @param maxAreaPx largest worm region, px
     * @param minElongation smallest elongation B²/(4A) of a worm region, ≥ 0
     * @param minAreaOfWorm smallest area as a fraction of a worm's ({@link #apply(Mat, double)}), in [0, 1]
     */
    public record Settings(int minAreaPx, long maxAreaPx, double minElongation, double minAreaOfWorm) {
        public Settings {
            Bounds.check("minAreaPx", minAreaPx, 1, 100_000_000, "pixels of a frame, at most 10^8");
            if (maxAreaPx < minAreaPx) {
                throw new ConfigException("maxAreaPx", "must be at least minAreaPx " + minAreaPx + ", got " + maxAreaPx);
            }
            Bounds.check("minElongation", minElongation, 0, 1000, "B²/(4A): a disc is about 3, an adult worm 10 to 20");
            if (!(minAreaOfWorm >= 0 && minAreaOfWorm <= 1)) {
                throw new ConfigException("minAreaOfWorm", "must be in [0, 1], got " + minAreaOfWorm);
            }
        }
    }

    /**
     * One worm-like region.
     *
     * @param box bounding box in the input's coordinates
     * @param areaPx pixel count
     * @param xPx centroid x, input px
     * @param yPx centroid y, input px
     * @param elongation B²/(4A)
     * @param wormShaped whether the elongation is at least the settings' minimum
     * @param mask its pixels within {@code box}, 8-bit 0/255 (other regions cleared); closed with the region
     */
    public record Region(Box box, int areaPx, double xPx, double yPx, double elongation, boolean wormShaped, Mat mask) implements AutoCloseable {
        @Override
        public void close() {
            mask.close();
        }
    }

    private final Settings settings;

    public WormRegions(Settings settings) {
        this.settings = settings;
    }

    /**
     * The candidate regions of {@code in} (8-bit, nonzero set), in scan order; empty when there is
     * none. {@code wormAreaPx} is a worm's typical area, or NaN when not known yet (then the largest
     * worm-shaped region's is taken): a cluster of touching worms must not make single worms look small.
     */
    public List<Region> apply(Mat in, double wormAreaPx) {
        return apply(List.of(new Piece(in, new Box(0, 0, in.cols(), in.rows()))), wormAreaPx);
    }

    /**
     * A piece of a field: its 8-bit mask (nonzero set) and where it lies, in the field's pixels.
     * Pieces must not meet or touch, and the field is unset outside them.
     */
    public record Piece(Mat mask, Box at) {
    }

    /**
     * The candidate regions of a field given as {@code pieces} ({@link #apply(Mat, double)} on the
     * whole field gives the same), in the field's scan order and coordinates.
     */
    public List<Region> apply(List<Piece> pieces, double wormAreaPx) {
        List<Mat> labelled = new ArrayList<>();
        try {
            List<Found> found = new ArrayList<>();
            for (Piece piece : pieces) {
                Mat labels = new Mat();
                labelled.add(labels);
                found.addAll(label(piece, labels));
            }
            double largest = 0;
            for (Found f : found) {
                if (f.sized && f.shaped && f.area > largest) {
                    largest = f.area;
                }
            }
            double worm = Double.isNaN(wormAreaPx) ? largest : wormAreaPx;
            found.sort(Comparator.comparingInt((Found f) -> f.box.y()).thenComparingInt(f -> f.firstX));
            List<Region> out = new ArrayList<>();
            for (Found f : found) {
                if (!f.sized || f.area < settings.minAreaOfWorm() * worm) {
                    continue;
                }
                Box local = f.box.shifted(-f.piece.x(), -f.piece.y());
                try (Rect r = new Rect(local.x(), local.y(), local.w(), local.h()); Mat view = new Mat(f.labels, r);
                        MatExpr label = opencv_core.equals(view, f.label)) {
                    out.add(new Region(f.box, f.area, f.xPx, f.yPx, f.elongation, f.shaped, label.asMat()));
                }
            }
            return out;
        } finally {
            labelled.forEach(Mat::close);
        }
    }

    /** A labelled region of a piece, in the field's coordinates. */
    private record Found(Box box, int area, double xPx, double yPx, double elongation, boolean sized, boolean shaped,
            int firstX, Mat labels, int label, Box piece) {
    }

    /** The regions of one piece, labelled into {@code labels}; counted over the set pixels only. */
    private List<Found> label(Piece piece, Mat labels) {
        Mat in = piece.mask();
        int n = opencv_imgproc.connectedComponents(in, labels, 8, opencv_core.CV_32S);
        if (n <= 1) {
            return List.of();
        }
        int w = labels.cols();
        int h = labels.rows();
        int ox = piece.at().x();
        int oy = piece.at().y();
        Stats st = new Stats(n);
        try (IntIndexer l = labels.createIndexer()) {
            int[] xy = MatImages.setPixels(in);
            for (int i = 0; i < xy.length; i += 2) {
                int x = xy[i];
                int y = xy[i + 1];
                int k = l.get(y, x);
                boolean edge = x == 0 || y == 0 || x == w - 1 || y == h - 1 || l.get(y, x - 1) != k
                        || l.get(y, x + 1) != k || l.get(y - 1, x) != k || l.get(y + 1, x) != k;
                st.add(k, x + ox, y + oy, edge);
            }
        }
        List<Found> out = new ArrayList<>(n - 1);
        for (int k = 1; k < n; k++) {
            Box box = new Box(st.x0[k], st.y0[k], st.x1[k] - st.x0[k] + 1, st.y1[k] - st.y0[k] + 1);
            out.add(new Found(box, st.area[k], st.sx[k] / st.area[k], st.sy[k] / st.area[k], st.elongation(k),
                    st.sized(k), st.shaped(k), st.firstX[k], labels, k, piece.at()));
        }
        return out;
    }

    /** Per-label counts of one pass over the labels. */
    private final class Stats {
        final int[] area;
        final int[] boundary;
        final int[] x0;
        final int[] y0;
        final int[] x1;
        final int[] y1;
        final double[] sx;
        final double[] sy;
        final int[] firstX;

        Stats(int n) {
            area = new int[n];
            boundary = new int[n];
            x0 = new int[n];
            y0 = new int[n];
            x1 = new int[n];
            y1 = new int[n];
            sx = new double[n];
            sy = new double[n];
            firstX = new int[n];
            Arrays.fill(x0, Integer.MAX_VALUE);
            Arrays.fill(y0, Integer.MAX_VALUE);
            Arrays.fill(x1, -1);
            Arrays.fill(y1, -1);
        }

        void add(int k, int x, int y, boolean edge) {
            if (area[k] == 0) {
                firstX[k] = x;
            }
            area[k]++;
            if (edge) {
                boundary[k]++;
            }
            sx[k] += x;
            sy[k] += y;
            x0[k] = Math.min(x0[k], x);
            x1[k] = Math.max(x1[k], x);
            y0[k] = Math.min(y0[k], y);
            y1[k] = y;
        }

        double elongation(int k) {
            return (double) boundary[k] * boundary[k] / (4.0 * area[k]);
        }

        boolean sized(int k) {
            return area[k] >= settings.minAreaPx() && area[k] <= settings.maxAreaPx();
        }

        boolean shaped(int k) {
            return elongation(k) >= settings.minElongation();
        }
    }
}
