package org.wormsim.analyzer;

import org.wormsim.base.Bounds;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Roi;

/**
 * Every WormAnalyzer setting, bound strictly from {@code resources/analyzer.json}, a
 * {@code --config} file and {@code --set} overrides; each part checks itself when it is made, so
 * a config that exists is valid. Command-line options apply typed overrides through the
 * {@code with…} methods.
 *
 * @param input what to read: ROI, frame range, frame rate, pixel size
 * @param threshold binarization
 * @param region worm region size limits
 * @param thinning thinning algorithm of passes 1 and 2
 * @param ends extension of the pruned centre line to the body tips
 * @param shape loop and too-short verdicts
 * @param tracking search window around the previous frame's worm
 * @param stage measurement of the background's (camera's) motion
 * @param coils the pose fit of frames the skeleton path cannot resolve
 * @param plate how many worms are followed, and what makes a region a worm on a plate of several
 */
public record AnalyzerConfig(Input input, Threshold threshold, Region region, Thinning.Settings thinning,
        EndExtension.Settings ends, Shape shape, Tracking tracking, Stage stage, Coils coils, Plate plate) {
    private static final ConfigLoader<AnalyzerConfig> LOADER = new ConfigLoader<>(AnalyzerConfig.class, "/analyzer.json");

    public AnalyzerConfig {
        present("input", input);
        present("threshold", threshold);
        present("region", region);
        present("thinning", thinning);
        present("ends", ends);
        present("shape", shape);
        present("tracking", tracking);
        present("stage", stage);
        present("coils", coils);
        present("plate", plate);
    }

    /** The loader of these settings: defaults {@code resources/analyzer.json}, then a file, then sets. */
    public static ConfigLoader<AnalyzerConfig> loader() {
        return LOADER;
    }

    public AnalyzerConfig withInput(Input i) {
        return new AnalyzerConfig(i, threshold, region, thinning, ends, shape, tracking, stage, coils, plate);
    }

    public AnalyzerConfig withThreshold(Threshold t) {
        return new AnalyzerConfig(input, t, region, thinning, ends, shape, tracking, stage, coils, plate);
    }

    public AnalyzerConfig withStage(Stage s) {
        return new AnalyzerConfig(input, threshold, region, thinning, ends, shape, tracking, s, coils, plate);
    }

    public AnalyzerConfig withPlate(Plate p) {
        return new AnalyzerConfig(input, threshold, region, thinning, ends, shape, tracking, stage, coils, p);
    }

    public AnalyzerConfig withCoils(Coils c) {
        return new AnalyzerConfig(input, threshold, region, thinning, ends, shape, tracking, stage, c, plate);
    }

    /**
     * @param roi the region analysed in every frame (JSON {@code "x,y,w,h"}, or {@code ""} for the
     *     whole frame)
     * @param frames the frames read (JSON {@code "from:to"}, inclusive, either side may be empty,
     *     or {@code "all"})
     * @param fps frame rate for timestamps, or 0 to read it from the container
     * @param umPerPx pixel size in µm, or 0 when unknown (outputs stay in pixels)
     */
    public record Input(Roi roi, FrameRange frames, double fps, double umPerPx) {
        public Input {
            present("roi", roi);
            present("frames", frames);
            Bounds.check("fps", fps, 0, 10_000, "a camera's frames per second; 0 reads the container's");
            if (umPerPx != 0) {
                Bounds.check("umPerPx", umPerPx, 0.01, 1000, "from a 100× objective's pixel to 1 mm; 0 for unknown");
            }
        }

        /** Whether the frame rate is given here rather than read from the container. */
        public boolean hasFps() {
            return fps > 0;
        }

        /** Whether the pixel size is known. */
        public boolean hasPixelSize() {
            return umPerPx > 0;
        }

        public Input withRoi(Roi r) {
            return new Input(r, frames, fps, umPerPx);
        }

        public Input withFrames(FrameRange f) {
            return new Input(roi, f, fps, umPerPx);
        }

        public Input withFps(double f) {
            return new Input(roi, frames, f, umPerPx);
        }

        public Input withUmPerPx(double u) {
            return new Input(roi, frames, fps, u);
        }
    }

    /**
     * @param method the binarization
     * @param polarity whether the worm is darker or lighter than its field, or decided per clip
     * @param local settings of the 3×3 rule
     * @param adaptive settings of the OpenCV adaptive threshold
     */
    public record Threshold(ThresholdMethod method, Polarity polarity, LocalThreshold.Settings local, Adaptive adaptive) {
        public Threshold {
            present("method", method);
            present("polarity", polarity);
            present("local", local);
            present("adaptive", adaptive);
        }

        /** The binarization stage of {@link #method()}. */
        public Thresholder stage() {
            return method == ThresholdMethod.ADAPTIVE ? new AdaptiveThreshold(adaptive) : new LocalThreshold(local);
        }

        public Threshold withMethod(ThresholdMethod m) {
            return new Threshold(m, polarity, local, adaptive);
        }

        public Threshold withPolarity(Polarity p) {
            return new Threshold(method, p, local, adaptive);
        }

        public Threshold withLocal(LocalThreshold.Settings l) {
            return new Threshold(method, polarity, l, adaptive);
        }

        public Threshold withAdaptive(Adaptive a) {
            return new Threshold(method, polarity, local, a);
        }
    }

    /**
     * OpenCV {@code adaptiveThreshold} (mean of a square block, inverted binary): worm where a pixel
     * is more than {@code offset} darker than its block's mean.
     *
     * @param blockSize block side, odd, ≥ 3
     * @param offset gray levels, ≥ 0
     */
    public record Adaptive(int blockSize, double offset) {
        public Adaptive {
            Bounds.check("blockSize", blockSize, 3, 1001, "an odd block side, px");
            if (blockSize % 2 == 0) {
                throw new ConfigException("blockSize", "must be odd, got " + blockSize);
            }
            Bounds.check("offset", offset, 0, 255, "gray levels of an 8-bit image");
        }

        public Adaptive withBlockSize(int b) {
            return new Adaptive(b, offset);
        }

        public Adaptive withOffset(double o) {
            return new Adaptive(blockSize, o);
        }
    }

    /**
     * @param openingRadiusPx radius r of the morphological opening applied to the threshold image
     *     (removes set structures narrower than 2r+1 px), 0 for none
     * @param minAreaPx smallest worm region, px; smaller means no worm
     * @param maxAreaFraction largest worm region as a fraction of the ROI; larger means no worm
     */
    public record Region(int openingRadiusPx, int minAreaPx, double maxAreaFraction) {
        public Region {
            if (openingRadiusPx < 0 || openingRadiusPx > 5) {
                throw new ConfigException("openingRadiusPx", "must be in 0 … 5, got " + openingRadiusPx);
            }
            Bounds.check("minAreaPx", minAreaPx, 1, 100_000_000, "pixels of a frame, at most 10^8");
            if (!(maxAreaFraction > 0 && maxAreaFraction <= 1)) {
                throw new ConfigException("maxAreaFraction", "must be in (0, 1], got " + maxAreaFraction);
            }
        }
    }

    /**
     * @param minHoleRadiusPx inscribed radius of an enclosed hole that makes the frame a loop, px
     * @param minRingOfBody thickness of the dark ring round such a hole, as a fraction of the dark
     *     region's widest part, from which it is agar enclosed by a coil rather than a light body core
     * @param minLengthPx shortest acceptable centre line, px
     * @param minLengthPerWidth shortest acceptable centre line in body widths (area / length)
     * @param minLengthOfRecent shortest acceptable centre line as a fraction of the median length of
     *     the clip's last {@value FrameAnalyzer#RECENT} measured frames (a body touching itself
     *     gives a short cut), 0 for no such check
     */
    public record Shape(int minHoleRadiusPx, double minRingOfBody, double minLengthPx, double minLengthPerWidth, double minLengthOfRecent) {
        public Shape {
            new LoopDetection.Settings(minHoleRadiusPx, minRingOfBody);
            Bounds.check("minLengthPx", minLengthPx, 0, 100_000, "px, within a frame's diagonal");
            Bounds.check("minLengthPerWidth", minLengthPerWidth, 0, 1000, "body widths; an adult is about 15");
            Bounds.fraction("minLengthOfRecent", minLengthOfRecent, "of the recent frames' median length");
        }
    }

    /** @param searchMarginPx margin around the previous frame's worm box searched first, px, ≥ 1 */
    public record Tracking(int searchMarginPx) {
        public Tracking {
            Bounds.check("searchMarginPx", searchMarginPx, 1, 100_000, "px, within a frame");
        }
    }

    /**
     * @param mode {@code OFF}, {@code ON} (measure the background's motion from frame to frame,
     *     {@link StageMotion}, and record the plate position of every frame) or {@code AUTO}
     *     (measure it over the first {@code autoProbeS} s and keep measuring only when the
     *     background moved at least {@code autoMinPx} there)
     * @param marginPx margin around the worm's boxes left out of that measurement, px, ≥ 0
     * @param minResponse phase-correlation peak below which a frame's shift is unreliable: the frame
     *     keeps the previous frame's position and becomes the reference, in [0, 1)
     * @param autoProbeS length of the auto mode's probe, s &gt; 0
     * @param autoMinPx background path length over the probe from which the camera moves, px &gt; 0
     * @param reducedSidePx short side to which frames are reduced (by an integer factor) before
     *     they are correlated, px, ≥ 32
     */
    public record Stage(StageMode mode, int marginPx, double minResponse, double autoProbeS, double autoMinPx,
            int reducedSidePx) {
        public Stage {
            present("mode", mode);
            Bounds.check("marginPx", marginPx, 0, 100_000, "px, within a frame");
            Bounds.fraction("minResponse", minResponse, "a phase-correlation peak");
            Bounds.check("autoProbeS", autoProbeS, 0.04, 3600, "from one frame at 25/s to an hour");
            Bounds.check("autoMinPx", autoMinPx, 0.01, 100_000, "px of background path, within a frame");
            Bounds.check("reducedSidePx", reducedSidePx, 32, 100_000, "px, from a coarse texture to a whole frame");
        }

        public Stage withMode(StageMode m) {
            return new Stage(m, marginPx, minResponse, autoProbeS, autoMinPx, reducedSidePx);
        }
    }

    /**
     * @param enabled whether frames the skeleton path leaves {@code loop} or {@code too_short} get
     *     a pose fitted to their silhouette ({@code coiled}, or {@code unresolved} when it fails)
     * @param maxResidual the largest residual of a fitted pose that is kept (worm pixels left out
     *     plus drawn pixels on background, over the worm's pixels), in (0, 1]
     * @param maxGapFrames the most frames waiting for the next clean frame; a longer coil is fitted
     *     forward in time only from there on, which bounds the memory it takes
     * @param minAreaOfBody the fewest silhouette pixels a kept fit may explain, as a fraction of the
     *     worm's area in its recent clean frames, in [0, 1): a body lying on itself hides little of
     *     its area, so a frame with much less shows only part of the worm (it fell apart into
     *     blobs, or lies partly outside the mask), and the whole body drawn into it is no line
     * @param minEndWidthOfBody a clean path is fitted like a coil when, next to either of its tips,
     *     it is thinner than this fraction of the worm's own half-width there, in [0, 1) (0: never):
     *     its end then runs along a track in the agar, debris or the body's edge, not the worm
     * @param maxEndSpeedLengthsPerS a clean path one of whose ends moved from where the line of
     *     the frame before put it (after the silhouette's shift) faster than this, in the worm's
     *     lengths a second, is also fitted from that line, in [0, 100] (0: never)
     * @param minPathResidual such a path is fitted only when, drawn with the worm's widths, its
     *     residual (a fraction of the worm's pixels) exceeds this, in [0, 1): a path that explains
     *     its silhouette this well has lost no end
     * @param minResidualGain the fit replaces the clean path when its residual is lower than the
     *     path's own by more than this, in [0, 1)
     */
    public record Coils(boolean enabled, double maxResidual, int maxGapFrames, double minAreaOfBody,
            double minEndWidthOfBody, double maxEndSpeedLengthsPerS, double minPathResidual,
            double minResidualGain) {
        public Coils {
            if (!(maxResidual > 0 && maxResidual <= 1)) {
                throw new ConfigException("maxResidual", "must be in (0, 1] (a fraction of the worm's pixels), got "
                        + maxResidual);
            }
            Bounds.check("maxGapFrames", maxGapFrames, 1, 100_000, "frames held in memory while a coil lasts");
            Bounds.fraction("minAreaOfBody", minAreaOfBody, "a fraction of the worm's area");
            Bounds.fraction("minEndWidthOfBody", minEndWidthOfBody, "a fraction of the worm's half-width");
            Bounds.check("maxEndSpeedLengthsPerS", maxEndSpeedLengthsPerS, 0, 100,
                    "body lengths a second; 0 never checks a clean path");
            Bounds.fraction("minPathResidual", minPathResidual, "a fraction of the worm's pixels");
            Bounds.fraction("minResidualGain", minResidualGain, "a fraction of the worm's pixels");
        }

        public Coils withEnabled(boolean on) {
            return new Coils(on, maxResidual, maxGapFrames, minAreaOfBody, minEndWidthOfBody, maxEndSpeedLengthsPerS,
                    minPathResidual, minResidualGain);
        }
    }

    /**
     * @param worms how many worms are followed: {@code all} (every worm-like region, each tracked
     *     with an identity), {@code 1} (the largest region in each frame, one worm per clip) or N
     *     (the N tracks seen longest)
     * @param minTrackS tracks seen for a shorter time are left out of the outputs (and counted), s ≥ 0
     * @param minElongation smallest elongation B²/(4A) of a region that starts a track ({@link WormRegions}), ≥ 0
     * @param minAreaOfWorm a region smaller than this fraction of a worm's typical area (the
     *     median area of the worms seen alone in the frames before; in the first frame, the largest
     *     worm-shaped region's) is not a worm, in [0, 1]
     */
    public record Plate(String worms, double minTrackS, double minElongation, double minAreaOfWorm) {
        /** The value of {@code worms} that follows every worm. */
        public static final String ALL = "all";

        public Plate {
            present("worms", worms);
            if (!worms.equals(ALL)) {
                int n;
                try {
                    n = Integer.parseInt(worms);
                } catch (NumberFormatException e) {
                    throw new ConfigException("worms", "must be all or a whole number of worms, got '" + worms + "'");
                }
                Bounds.check("worms", n, 1, 10_000, "worms on a plate");
            }
            Bounds.check("minTrackS", minTrackS, 0, 1e6, "s of a clip");
            new WormRegions.Settings(1, 1, minElongation, minAreaOfWorm);
        }

        /** Whether the clip is analysed as one worm, the largest region of each frame (today's single-worm path). */
        public boolean single() {
            return worms.equals("1");
        }

        /** How many tracks are kept at most: all of them ({@link Integer#MAX_VALUE}) or N. */
        public int maxTracks() {
            return worms.equals(ALL) ? Integer.MAX_VALUE : Integer.parseInt(worms);
        }

        public Plate withWorms(String w) {
            return new Plate(w, minTrackS, minElongation, minAreaOfWorm);
        }

        public Plate withMinTrackS(double s) {
            return new Plate(worms, s, minElongation, minAreaOfWorm);
        }
    }

    private static void present(String field, Object v) {
        if (v == null) {
            throw new ConfigException(field, "is missing");
        }
    }
}
