package org.wormsim.analyzer;

import java.util.List;

import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;

import org.wormsim.base.Box;
/**
 * Every WormAnalyzer setting, bound strictly from {@code resources/analyzer.json}, a
 * {@code --config} file and {@code --set} overrides; each part checks itself.
 *
 * @param input what to read: ROI, frame range, frame rate, pixel size
 * @param threshold binarization
 * @param region worm region size limits
 * @param thinning thinning algorithm of passes 1 and 2
 * @param ends extension of the pruned centre line to the body tips
 * @param shape loop and too-short verdicts
 * @param tracking search window around the previous frame's worm
 * @param stage measurement of the background's (camera's) motion
 */
public record AnalyzerConfig(Input input, Threshold threshold, Region region, Thinning.Settings thinning,
        EndExtension.Settings ends, Shape shape, Tracking tracking, Stage stage) {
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
    }

    /** The loader of these settings: defaults {@code resources/analyzer.json}, then a file, then sets. */
    public static ConfigLoader<AnalyzerConfig> loader() {
        return LOADER;
    }

    /**
     * @param roi {@code x,y,w,h} in pixels, or {@code ""} for the full frame
     * @param frames {@code from:to} (inclusive, either side may be empty), or {@code all}
     * @param fps frame rate for timestamps, or 0 to read it from the container
     * @param umPerPx pixel size in µm, or 0 when unknown (outputs stay in pixels)
     */
    public record Input(String roi, String frames, double fps, double umPerPx) {
        public Input {
            present("roi", roi);
            present("frames", frames);
            parseRoi("roi", roi);
            parseFrames("frames", frames);
            if (!(fps >= 0) || !Double.isFinite(fps)) {
                throw new ConfigException("fps", "must be > 0, or 0 for the container's, got " + fps);
            }
            if (!(umPerPx >= 0) || !Double.isFinite(umPerPx)) {
                throw new ConfigException("umPerPx", "must be > 0, or 0 for unknown, got " + umPerPx);
            }
        }

        /** The ROI, or null for the full frame. */
        public Box roiBox() {
            return parseRoi("roi", roi);
        }

        /** {from, to}; to = −1 for the end. */
        public int[] frameRange() {
            return parseFrames("frames", frames);
        }
    }

    /**
     * @param method {@code local} (3×3 rule, {@link LocalThreshold}) or {@code adaptive} (OpenCV)
     * @param polarity {@code dark} worm on a light field, {@code light} worm on a dark field, or
     *     {@code auto} (decided on a clip's first frame)
     * @param local settings of the 3×3 rule
     * @param adaptive settings of the OpenCV adaptive threshold
     */
    public record Threshold(String method, String polarity, LocalThreshold.Settings local, Adaptive adaptive) {
        public Threshold {
            oneOf("method", method, "local", "adaptive");
            oneOf("polarity", polarity, "auto", "dark", "light");
            present("local", local);
            present("adaptive", adaptive);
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
            if (blockSize < 3 || blockSize % 2 == 0) {
                throw new ConfigException("blockSize", "must be odd and >= 3, got " + blockSize);
            }
            if (!(offset >= 0) || !Double.isFinite(offset)) {
                throw new ConfigException("offset", "must be >= 0, got " + offset);
            }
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
            if (minAreaPx < 1) {
                throw new ConfigException("minAreaPx", "must be >= 1, got " + minAreaPx);
            }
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
            if (!(minLengthPx >= 0) || !(minLengthPerWidth >= 0)) {
                throw new ConfigException("minLengthPx", "lengths must be >= 0");
            }
            if (!(minLengthOfRecent >= 0 && minLengthOfRecent < 1)) {
                throw new ConfigException("minLengthOfRecent", "must be in [0, 1), got " + minLengthOfRecent);
            }
        }
    }

    /** @param searchMarginPx margin around the previous frame's worm box searched first, px, ≥ 1 */
    public record Tracking(int searchMarginPx) {
        public Tracking {
            if (searchMarginPx < 1) {
                throw new ConfigException("searchMarginPx", "must be >= 1, got " + searchMarginPx);
            }
        }
    }

    /**
     * @param mode {@code off}, {@code on} (measure the background's motion between frames,
     *     {@code video.StageMotion}, and record the plate position of every frame) or {@code auto}
     *     (measure it over the first {@code autoProbeS} s and keep measuring only when the
     *     background moved at least {@code autoMinPx} there)
     * @param marginPx margin around the worm's boxes left out of that measurement, px, ≥ 0
     * @param minResponse phase-correlation peak below which a frame's shift is unreliable and taken
     *     as 0, in [0, 1)
     * @param autoProbeS length of the auto mode's probe, s &gt; 0
     * @param autoMinPx background path length over the probe from which the camera moves, px &gt; 0
     */
    public record Stage(String mode, int marginPx, double minResponse, double autoProbeS, double autoMinPx) {
        public Stage {
            if (!List.of("off", "on", "auto").contains(mode)) {
                throw new ConfigException("mode", "must be off, on or auto, got '" + mode + "'");
            }
            if (marginPx < 0) {
                throw new ConfigException("marginPx", "must be >= 0, got " + marginPx);
            }
            if (!(minResponse >= 0 && minResponse < 1)) {
                throw new ConfigException("minResponse", "must be in [0, 1), got " + minResponse);
            }
            if (!(autoProbeS > 0) || !(autoMinPx > 0)) {
                throw new ConfigException("autoProbeS", "autoProbeS and autoMinPx must be > 0");
            }
        }
    }

    /** Parses {@code x,y,w,h}; null for {@code ""}. */
    public static Box parseRoi(String field, String s) {
        if (s.isBlank()) {
            return null;
        }
        String[] p = s.split(",");
        if (p.length != 4) {
            throw new ConfigException(field, "expected x,y,w,h, got '" + s + "'");
        }
        int[] v = new int[4];
        for (int i = 0; i < 4; i++) {
            try {
                v[i] = Integer.parseInt(p[i].trim());
            } catch (NumberFormatException e) {
                throw new ConfigException(field, "expected integers x,y,w,h, got '" + s + "'");
            }
        }
        if (v[0] < 0 || v[1] < 0 || v[2] < 1 || v[3] < 1) {
            throw new ConfigException(field, "needs x, y >= 0 and w, h >= 1, got '" + s + "'");
        }
        return new Box(v[0], v[1], v[2], v[3]);
    }

    /** Parses {@code from:to} (inclusive, sides optional) or {@code all} into {from, to or −1}. */
    public static int[] parseFrames(String field, String s) {
        if (s.equals("all")) {
            return new int[] {0, -1};
        }
        int c = s.indexOf(':');
        if (c < 0) {
            throw new ConfigException(field, "expected from:to or all, got '" + s + "'");
        }
        try {
            String a = s.substring(0, c).trim();
            String b = s.substring(c + 1).trim();
            int from = a.isEmpty() ? 0 : Integer.parseInt(a);
            int to = b.isEmpty() ? -1 : Integer.parseInt(b);
            if (from < 0 || (to >= 0 && to < from) || to < -1) {
                throw new ConfigException(field, "needs 0 <= from <= to, got '" + s + "'");
            }
            return new int[] {from, to};
        } catch (NumberFormatException e) {
            throw new ConfigException(field, "expected integers from:to, got '" + s + "'");
        }
    }

    private static void oneOf(String field, String v, String... allowed) {
        present(field, v);
        for (String a : allowed) {
            if (a.equals(v)) {
                return;
            }
        }
        throw new ConfigException(field, "must be one of " + String.join(", ", allowed) + ", got '" + v + "'");
    }

    private static void present(String field, Object v) {
        if (v == null) {
            throw new ConfigException(field, "is missing");
        }
    }
}
