package org.wormsim.analyzer;

import java.util.List;
import org.bytedeco.javacpp.PointerScope;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.MatImages;

/**
 * The WormAnalyzer pipeline for one clip (docs/ANALYZER.md): threshold → opening → largest dark region →
 * hole filling → loop check → triple-pass thinning → endpoint pruning → length check → extension
 * of both ends to the body tips (after the length check, so verdicts do not depend on it). It works on a
 * search window, the previous frame's worm box grown by a margin, and falls back to the whole ROI
 * when the window holds no worm or the worm reaches the window's edge; the background level and
 * noise that the threshold compares with are estimated on the whole ROI every frame, so the
 * result does not depend on the window. It keeps that box (and the
 * clip's polarity) between frames, so use one instance per clip, in frame order: {@link #prepare}
 * (polarity, background map) from one thread and {@link #analyze(Prepared)} from one thread, which
 * may be another. OpenCV runs single-threaded ({@code setNumThreads(1)}, process-wide, set once when
 * this class loads): a clip's frames are decoded and prepared on other threads while one analyses
 * them, and OpenCV's own worker threads would only compete with those, idle ones spinning.
 */
public final class FrameAnalyzer {
    static {
        opencv_core.setNumThreads(1);
    }

    /** Background statistics are taken on every 3rd pixel of every 3rd row of the ROI. */
    private static final int BACKGROUND_STEP = 3;
    /** Background pixels kept around the worm's box for the stages that step along the body, px. */
    private static final int PATCH_MARGIN = 3;
    /** How many recent centre-line lengths the relative length check looks at. */
    public static final int RECENT = 25;
    /** The relative length check starts once this many lengths are known. */
    private static final int RECENT_MIN = 10;
    private final AnalyzerConfig config;
    private final Thresholder threshold;
    /** The threshold when it is the local rule, else null. */
    private final LocalThreshold local;
    private final Opening opening;
    private final LargestRegion largest = new LargestRegion();
    private final HoleFilling holes = new HoleFilling();
    private final LoopDetection loops;
    private final Thinning thinning;
    private final EndpointPruning pruning = new EndpointPruning();
    private final EndExtension ends;
    private final Box roi;
    private Box previous;
    private final double[] recent = new double[RECENT];
    private int recentCount;
    /** Frames in a row whose path the relative length check has rejected. */
    private int shortRun;
    /** Written by {@link #prepare} on the first frame, read after it through the queue or the same thread. */
    private volatile Boolean light;

    /**
     * @param config settings
     * @param roi the region analysed, full-frame pixels (frames handed in are this region)
     */
    public FrameAnalyzer(AnalyzerConfig config, Box roi) {
        this.config = config;
        this.threshold = config.threshold().stage();
        this.local = threshold instanceof LocalThreshold l ? l : null;
        this.loops = new LoopDetection(new LoopDetection.Settings(config.shape().minHoleRadiusPx(),
                config.shape().minRingOfBody()));
        this.thinning = new Thinning(config.thinning());
        this.ends = new EndExtension(config.ends());
        this.opening = new Opening(config.region().openingRadiusPx());
        this.roi = roi;
        Polarity pol = config.threshold().polarity();
        this.light = pol == Polarity.AUTO ? null : pol == Polarity.LIGHT;
    }

    /** The settings of the pose fit of frames this pipeline leaves unresolved. */
    public AnalyzerConfig.Coils coils() {
        return config.coils();
    }

    /** The region analysed, full-frame px. */
    public Box roi() {
        return roi;
    }

    /** Whether the worm was taken as lighter than its field (decided on the first frame when auto). */
    public boolean wormIsLight() {
        return Boolean.TRUE.equals(light);
    }

    /**
     * A frame made ready for {@link #analyze(Prepared)}: the ROI as a Mat (inverted when the worm is
     * light) and its background map, both native; {@link #analyze(Prepared)} closes it, and so must
     * whoever drops one unanalysed.
     */
    public static final class Prepared implements AutoCloseable {
        private final Mat image;
        private final BackgroundMap background;
        /** A plate's dark areas ({@link LocalThreshold#applyIn}), found here off the analysing thread; null on one worm. */
        private final DarkAreas.Found dark;

        private Prepared(Mat image, BackgroundMap background, DarkAreas.Found dark) {
            this.image = image;
            this.background = background;
            this.dark = dark;
        }

        @Override
        public void close() {
            background.close();
            image.close();
        }
    }

    /**
     * The per-frame work that needs no other frame: the polarity (decided on the first frame when
     * auto), the ROI as a Mat, the background map, and on a plate its dark areas. Call it from one thread in frame order; it may
     * run on another thread than {@link #analyze(Prepared)} (the decode side of a clip), handing
     * frames over through a queue.
     */
    public Prepared prepare(GrayImage image) {
        Mat roiMat = MatImages.toMat(image);
        try {
            if (light == null) {
                light = new PolarityDetection().apply(roiMat);
            }
            if (light) {
                opencv_core.bitwise_not(roiMat, roiMat);
            }
            BackgroundMap bg = BackgroundMap.of(roiMat, BACKGROUND_STEP);
            try {
                return new Prepared(roiMat, bg, config.plate().single() || local == null ? null
                        : local.darkAreas(roiMat, bg));
            } catch (RuntimeException e) {
                bg.close();
                throw e;
            }
        } catch (RuntimeException e) {
            roiMat.close();
            throw e;
        }
    }

    /** Analyses the next frame: {@code image} is the ROI's pixels ({@link #prepare} then {@link #analyze(Prepared)}). */
    public FrameAnalysis analyze(GrayImage image) {
        return analyze(prepare(image));
    }

    /**
     * Analyses the next prepared frame, in frame order, and closes it. All native memory the stages
     * use for it is released before this returns (one {@link PointerScope} per frame).
     */
    public FrameAnalysis analyze(Prepared frame) {
        try (frame; PointerScope scope = new PointerScope()) {
            Mat roiMat = frame.image;
            BackgroundMap bg = frame.background;
            Box full = new Box(0, 0, roiMat.cols(), roiMat.rows());
            FrameAnalysis r = null;
            if (previous != null) {
                Box window = previous.grown(config.tracking().searchMarginPx(), full);
                if (window != null && !window.equals(full)) {
                    r = inWindow(roiMat, bg, window, full, true);
                }
            }
            if (r == null) {
                r = inWindow(roiMat, bg, full, full, false);
            }
            previous = r.maskBox();
            return r;
        }
    }

    /**
     * Median of the recent accepted lengths (a body lying on itself for many frames does not pull
     * it down; a run of rejected ones longer than a coil may last, {@code coils.maxGapFrames},
     * starts it afresh, so a real change of apparent length is followed); 0 until enough.
     */
    private double recentMedian() {
        int n = Math.min(recentCount, RECENT);
        if (n < RECENT_MIN) {
            return 0;
        }
        double[] v = java.util.Arrays.copyOf(recent, n);
        java.util.Arrays.sort(v);
        return v[n / 2];
    }

    /** The analysis within {@code window}, or null when it must be redone on the whole ROI. */
    private FrameAnalysis inWindow(Mat image, BackgroundMap bg, Box window, Box full, boolean mayRetry) {
        Mat g = window.equals(full) ? image : new Mat(image, rect(window));
        LargestRegion.Region worm;
        Mat levels = bg.levels(window);
        try (Mat bin = threshold.apply(g, levels, bg.sigma()); Mat open = opening.apply(bin)) {
            worm = largest.apply(open);
        }
        if (worm == null || worm.area() < config.region().minAreaPx()) {
            return mayRetry ? null : FrameAnalysis.none(FrameStatus.NO_WORM);
        }
        return ofRegion(g, levels, worm.mask(), worm.box(), worm.area(), window, full, mayRetry);
    }

    /**
     * Every worm-like region of the prepared frame's whole ROI ({@link WormRegions}, settings
     * {@code region} and {@code plate}), thresholded and opened as a single worm's window is;
     * {@code wormAreaPx} is a worm's typical area, NaN when not known yet. The returned frame owns
     * {@code frame} and closes it.
     */
    public PlateFrame plate(Prepared frame, double wormAreaPx) {
        PointerScope scope = new PointerScope();
        try {
            Mat roiMat = frame.image;
            Box full = new Box(0, 0, roiMat.cols(), roiMat.rows());
            AnalyzerConfig.Plate p = config.plate();
            WormRegions stage = new WormRegions(new WormRegions.Settings(config.region().minAreaPx(),
                    (long) (config.region().maxAreaFraction() * full.w() * full.h()), p.minElongation(), p.minAreaOfWorm()));
            try (Thresholder.Sparse bin = frame.dark != null ? local.applyIn(roiMat, frame.background, frame.dark)
                    : threshold.applySparse(roiMat, frame.background)) {
                List<WormRegions.Piece> pieces = new java.util.ArrayList<>();
                for (Box a : bin.areas()) {
                    try (Mat view = new Mat(bin.out(), rect(a))) {
                        pieces.add(new WormRegions.Piece(opening.apply(view), a));
                    }
                }
                return new PlateFrame(frame.image, frame.background, frame, scope, stage.apply(pieces, wormAreaPx));
            }
        } catch (RuntimeException e) {
            scope.close();
            frame.close();
            throw e;
        }
    }

    /**
     * The rest of the pipeline on one worm of a plate: region {@code region} of {@code frame}
     * (found by another instance's {@link #plate}). A worm whose own search window holds it alone
     * is thresholded there, as a single worm is, so a lone worm comes out as on the single-worm
     * path; otherwise (first frame, near another worm, parts) the plate's region is analysed from
     * hole filling onwards, with the regions {@code parts} (more of the same body, e.g. a coil seen
     * as two blobs) joined to it. Use one instance per worm, in frame order: it keeps that worm's
     * recent lengths and box.
     */
    public FrameAnalysis analyzeRegion(PlateFrame frame, int region, List<Integer> parts) {
        Box full = new Box(0, 0, frame.image().cols(), frame.image().rows());
        FrameAnalysis r = parts.isEmpty() ? inOwnWindow(frame, region, full) : null;
        if (r == null) {
            r = ofRegions(frame, region, parts, full);
        }
        previous = r.maskBox();
        return r;
    }

    /**
     * What a single worm's analysis gives ({@link #inWindow}): the largest region of the previous
     * frame's box grown by the search margin, thresholded there, when it is this worm's (it lies on
     * region {@code region}'s pixels and on no other region's) and does not reach the window's
     * edge; null otherwise.
     */
    private FrameAnalysis inOwnWindow(PlateFrame frame, int region, Box full) {
        Box window = previous == null ? null : previous.grown(config.tracking().searchMarginPx(), full);
        if (window == null || window.equals(full)) {
            return null;
        }
        Mat g = new Mat(frame.image(), rect(window));
        Mat levels = frame.background().levels(window);
        LargestRegion.Region worm;
        try (Mat bin = threshold.apply(g, levels, frame.background().sigma()); Mat open = opening.apply(bin)) {
            worm = largest.apply(open);
        }
        if (worm == null || worm.area() < config.region().minAreaPx()
                || !frame.liesOnlyOn(region, worm.box().shifted(window.x(), window.y()), worm.mask())) {
            return null;
        }
        return ofRegion(g, levels, worm.mask(), worm.box(), worm.area(), window, full, true);
    }

    /** The pipeline on region {@code region} of the plate's own threshold, with the regions {@code parts} joined to it. */
    private FrameAnalysis ofRegions(PlateFrame frame, int region, List<Integer> parts, Box full) {
        List<WormRegions.Region> all = new java.util.ArrayList<>();
        all.add(frame.regions().get(region));
        parts.forEach(i -> all.add(frame.regions().get(i)));
        Box box = all.get(0).box();
        for (WormRegions.Region q : all) {
            box = union(box, q.box());
        }
        Box window = box.grown(PATCH_MARGIN + 1, full);
        Mat g = new Mat(frame.image(), rect(window));
        Mat levels = frame.background().levels(window);
        Box b = box.shifted(-window.x(), -window.y());
        Mat mask = new Mat(b.h(), b.w(), opencv_core.CV_8UC1, new Scalar(0.0));
        int area = 0;
        for (WormRegions.Region q : all) {
            try (Mat dst = new Mat(mask, new Rect(q.box().x() - box.x(), q.box().y() - box.y(), q.box().w(), q.box().h()))) {
                opencv_core.bitwise_or(dst, q.mask(), dst);
            }
            area += q.areaPx();
        }
        return ofRegion(g, levels, mask, b, area, window, full, false);
    }

    private static Box union(Box a, Box b) {
        int x = Math.min(a.x(), b.x());
        int y = Math.min(a.y(), b.y());
        return new Box(x, y, Math.max(a.right(), b.right()) - x, Math.max(a.bottom(), b.bottom()) - y);
    }

    /**
     * The pipeline from hole filling on, for the worm region {@code wormMask} (its box {@code b} in
     * window px, {@code area} set pixels) of the search window {@code window}; null when it must be
     * redone on the whole ROI.
     */
    private FrameAnalysis ofRegion(Mat g, Mat levels, Mat wormMask, Box b, int area, Box window, Box full,
            boolean mayRetry) {
        Box inRoi = b.shifted(window.x(), window.y());
        boolean atRoiEdge = inRoi.x() == 0 || inRoi.y() == 0 || inRoi.right() == full.w() || inRoi.bottom() == full.h();
        boolean atWindowEdge = b.x() == 0 || b.y() == 0 || b.right() == window.w() || b.bottom() == window.h();
        if (mayRetry && atWindowEdge && !atRoiEdge) {
            return null;
        }
        Mat filled = holes.apply(wormMask);
        int filledArea = opencv_core.countNonZero(filled);
        if (filledArea > config.region().maxAreaFraction() * full.w() * full.h()) {
            return FrameAnalysis.none(FrameStatus.NO_WORM);
        }
        BinaryImage mask = MatImages.binary(filled);
        if (atRoiEdge) {
            return new FrameAnalysis(FrameStatus.TOUCHES_BORDER, inRoi, mask, null);
        }
        if (filledArea != area) {
            try (Mat agar = loops.enclosedAgar(wormMask, filled)) {
                if (agar != null) {
                    opencv_core.subtract(filled, agar, filled);
                    return new FrameAnalysis(FrameStatus.LOOP, inRoi, MatImages.binary(filled), MatImages.binary(wormMask), null);
                }
            }
        }
        BinaryImage skel = thinning.line(filled);
        EndpointPruning.Result p = pruning.apply(skel);
        if (p.status() != FrameStatus.OK) {
            return new FrameAnalysis(p.status(), inRoi, mask, p.status() == FrameStatus.LOOP ? MatImages.binary(wormMask) : null, skel);
        }
        Spine local = p.path();
        double len = local.length();
        double width = filledArea / Math.max(1, len);
        if (len < config.shape().minLengthPx() || len < config.shape().minLengthPerWidth() * width) {
            return new FrameAnalysis(FrameStatus.TOO_SHORT, inRoi, mask, MatImages.binary(wormMask), skel);
        }
        boolean shortCut = len < config.shape().minLengthOfRecent() * recentMedian();
        if (!shortCut) {
            recent[recentCount++ % RECENT] = len;
            shortRun = 0;
        } else if (++shortRun >= config.coils().maxGapFrames()) {
            recentCount = 0;
            shortRun = 0;
        }
        if (shortCut) {
            return new FrameAnalysis(FrameStatus.TOO_SHORT, inRoi, mask, MatImages.binary(wormMask), skel);
        }
        Box patchBox = b.grown(PATCH_MARGIN, new Box(0, 0, window.w(), window.h()));
        int ox = b.x() - patchBox.x();
        int oy = b.y() - patchBox.y();
        WormPatch patch;
        try (Mat padded = new Mat(patchBox.h(), patchBox.w(), opencv_core.CV_8UC1, new Scalar(0.0));
                Mat inner = new Mat(padded, new Rect(ox, oy, b.w(), b.h())); Mat grayBox = new Mat(g, rect(patchBox));
                Mat levelBox = new Mat(levels, rect(patchBox))) {
            filled.copyTo(inner);
            patch = WormPatch.of(padded, grayBox, levelBox);
        }
        Spine extended = ends.apply(local.translated(ox, oy), patch);
        double[] widths = EndWidths.of(extended, patch);
        double[] profile = EndWidths.profile(extended, patch, FrameAnalysis.PROFILE);
        double[] xy = extended.toArray();
        for (int i = 0; i < xy.length; i += 2) {
            xy[i] += patchBox.x() + window.x() + roi.x();
            xy[i + 1] += patchBox.y() + window.y() + roi.y();
        }
        return new FrameAnalysis(FrameStatus.OK, Spine.of(xy), inRoi, mask, null, skel, widths, profile);
    }

    private static Rect rect(Box b) {
        return new Rect(b.x(), b.y(), b.w(), b.h());
    }
}
