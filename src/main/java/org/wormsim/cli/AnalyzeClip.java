package org.wormsim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.base.FrameRange;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.batch.BatchItem;
import org.wormsim.io.CentreLineFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Version;
import org.wormsim.io.Wcon;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.video.FrameSource;
import org.wormsim.video.OverlayWriter;

/**
 * Analyses one clip into its outputs in the output folder: {@code NAME.body.txt}, {@code NAME.wcon}
 * (or {@code NAME.wcon.zip})
 * and, on request, an overlay ({@code NAME.overlay.avi} for videos, {@code NAME.overlay/} of PNGs
 * for image folders). Each output is written atomically and the centre-line file last, so a centre-line file
 * that exists is complete; a clip whose centre-line file is newer than the input and records the same
 * settings and analyzer version is skipped.
 */
final class AnalyzeClip {
    /** What became of one clip. */
    record Outcome(Path input, int frames, Map<FrameStatus, Integer> counts, Path centreLineFile, String stageNote) {
        /** {@code INPUT: N frames: ok n, ... -> CENTRELINE_FILE[; stage motion note]}. */
        String line() {
            StringBuilder b = new StringBuilder().append(input).append(": ").append(frames).append(" frames:");
            String sep = " ";
            for (FrameStatus s : FrameStatus.values()) {
                Integer n = counts.get(s);
                if (n != null) {
                    b.append(sep).append(s.token()).append(' ').append(n);
                    sep = ", ";
                }
            }
            b.append(" -> ").append(centreLineFile);
            return (stageNote.isEmpty() ? b : b.append("; ").append(stageNote)).toString();
        }
    }

    /** One clip of a batch: up to date when its outputs are current, run by {@link #run}. */
    final class Item implements BatchItem {
        private final Path input;
        private final Path outDir;

        private Item(Path input, Path outDir) {
            this.input = input;
            this.outDir = outDir;
        }

        @Override
        public String id() {
            return input.toString();
        }

        @Override
        public boolean upToDate() throws IOException {
            return AnalyzeClip.this.upToDate(input, outDir);
        }

        @Override
        public String skippedLine() {
            return input + ": up to date, skipped (" + outDir.resolve(baseName(input) + CentreLineFile.SUFFIX)
                    + "; --force redoes it)";
        }

        @Override
        public String run() throws IOException {
            return AnalyzeClip.this.run(input, outDir).line();
        }
    }

    private final AnalyzerConfig config;
    private final String settingsJson;
    private final boolean overlay;
    private final boolean wconZip;
    private final AnalyzeProgress progress;

    AnalyzeClip(AnalyzerConfig config, String settingsJson, boolean overlay, boolean wconZip, AnalyzeProgress progress) {
        this.wconZip = wconZip;
        this.config = config;
        this.settingsJson = settingsJson;
        this.overlay = overlay;
        this.progress = progress;
    }

    /** Output base name of an input: its file name without extension (a folder's own name). */
    static String baseName(Path input) {
        Path fn = input.toAbsolutePath().normalize().getFileName();
        String n = fn == null ? "input" : fn.toString();
        int dot = n.lastIndexOf('.');
        return !Files.isDirectory(input) && dot > 0 ? n.substring(0, dot) : n;
    }

    /** This clip as a batch item writing into {@code outDir}. */
    Item item(Path input, Path outDir) {
        return new Item(input, outDir);
    }

    Outcome run(Path input, Path outDir) throws IOException {
        String name = baseName(input);
        Path body = outDir.resolve(name + CentreLineFile.SUFFIX);
        Path wcon = outDir.resolve(Wcon.fileName(name, wconZip));
        Path over = overlayPath(input, outDir);
        removeLeftovers(outDir, name);
        AnalyzerConfig.Input in = config.input();
        FrameRange range = in.frames();
        double fps = in.hasFps() ? in.fps() : Double.NaN;
        try (FrameSource src = FrameSource.open(input, in.roi(), fps, range)) {
            double usedFps = in.hasFps() ? in.fps() : src.nativeFps();
            FrameAnalyzer analyzer = new FrameAnalyzer(config, src.roi());
            int expected = src.expectedFrames() < 0 ? -1
                    : (range.toEnd() ? src.expectedFrames() : Math.min(src.expectedFrames(), range.to() + 1)) - range.from();
            progress.start(name, expected);
            int[] sizeSeen = {src.width(), src.height(), 0};
            List<CentreLineFrame> frames;
            StageTracking stage = new StageTracking(config.stage());
            try (OverlayWriter ow = overlay ? new OverlayWriter(over, Files.isDirectory(input), usedFps, src.roi()) : null) {
                frames = AnalyzeRunner.run(src, analyzer, stage, (f, a) -> {
                    if (f.frameWidth() > 0 && (f.frameWidth() != sizeSeen[0] || f.frameHeight() != sizeSeen[1])) {
                        sizeSeen[2] = 1;
                    }
                    if (ow != null) {
                        if (a == null) {
                            ow.write(f.index(), f.image(), null, null, null, FrameStatus.DECODE_ERROR.token());
                        } else {
                            ow.write(f.index(), f.image(), a.mask(), a.maskBox(), a.pathPx(), a.status().token());
                        }
                    }
                }, progress);
                if (frames.isEmpty()) {
                    throw new InputException(input + ": no frames");
                }
                progress.finish();
                Map<String, String> prov = new LinkedHashMap<>();
                prov.put("analyzer", "wormsim " + Version.get());
                prov.put("polarity", analyzer.wormIsLight() ? "light worm on dark field" : "dark worm on light field");
                if (sizeSeen[2] != 0) {
                    prov.put("frame_size_note", "images differ in size; frame_size is the first one's and each path"
                            + " is in its own image's pixels");
                }
                if (!stage.measured()) {
                    frames = frames.stream().map(CentreLineFrame::withoutStage).toList();
                }
                if (!stage.note().isEmpty()) {
                    prov.put("stage_motion", stage.note() + (stage.measured()
                            ? "; phase correlation of consecutive frames, worm masked; plate = image + stage" : ""));
                }
                prov.put("settings", settingsJson);
                CentreLineRecording rec = new CentreLineRecording(input.toAbsolutePath().normalize().toString(), src.width(),
                        src.height(), src.roi(), usedFps,
                        in.hasPixelSize() ? in.umPerPx() : Double.NaN, prov, frames, null);
                writeWcon(wcon, rec);
                if (ow != null) {
                    ow.commit();
                }
                CentreLineFile.write(body, rec);
            }
            Map<FrameStatus, Integer> counts = new EnumMap<>(FrameStatus.class);
            for (CentreLineFrame f : frames) {
                counts.merge(f.status(), 1, Integer::sum);
            }
            return new Outcome(input, frames.size(), counts, body, stage.note());
        }
    }

    /** Deletes temporary outputs of this clip left by an interrupted earlier run (hidden {@code .NAME.*} files). */
    private static void removeLeftovers(Path outDir, String name) throws IOException {
        if (!Files.isDirectory(outDir)) {
            return;
        }
        String prefix = "." + name + ".";
        try (Stream<Path> s = Files.list(outDir)) {
            for (Path p : s.filter(p -> p.getFileName().toString().startsWith(prefix)).toList()) {
                if (Files.isDirectory(p)) {
                    try (Stream<Path> w = Files.walk(p)) {
                        for (Path q : w.sorted(java.util.Comparator.reverseOrder()).toList()) {
                            Files.deleteIfExists(q);
                        }
                    }
                } else {
                    Files.deleteIfExists(p);
                }
            }
        }
    }

    private static void writeWcon(Path wcon, CentreLineRecording rec) throws IOException {
        boolean um = rec.hasPixelSize();
        List<SkeletonFrame> sf = new ArrayList<>(rec.frames().size());
        for (CentreLineFrame f : rec.frames()) {
            sf.add(new SkeletonFrame(f.index(), f.timeS(), f.status(),
                    f.ok() ? (um ? f.pathPx().scaled(rec.umPerPx()) : f.pathPx()) : null));
        }
        Map<String, String> prov = new LinkedHashMap<>(rec.provenance());
        prov.put("source", rec.source());
        prov.put("units_note", um ? "um, from um_per_px " + rec.umPerPx() : "pixels: no pixel size was given");
        Wcon.writeFrames(wcon, um ? LengthUnit.UM : LengthUnit.PX, rec.fps(), "pixel_path", prov, sf, Wcon.Head.UNKNOWN);
    }

    private static Path overlayPath(Path input, Path outDir) {
        return outDir.resolve(baseName(input) + (Files.isDirectory(input) ? ".overlay" : ".overlay.avi"));
    }

    /**
     * True when the clip's centre-line file is newer than the input and records the same settings and
     * analyzer version, and its WCON (and overlay, if asked for) exist.
     */
    private boolean upToDate(Path input, Path outDir) throws IOException {
        String name = baseName(input);
        Path body = outDir.resolve(name + CentreLineFile.SUFFIX);
        Path wcon = outDir.resolve(Wcon.fileName(name, wconZip));
        Path over = overlayPath(input, outDir);
        if (!Files.isRegularFile(body) || !Files.exists(wcon) || (overlay && !Files.exists(over)) || !Files.exists(input)) {
            return false;
        }
        Map<String, String> h = CentreLineFile.readHeader(body);
        if (!settingsJson.equals(h.get("settings")) || !("wormsim " + Version.get()).equals(h.get("analyzer"))) {
            return false;
        }
        FileTime made = Files.getLastModifiedTime(body);
        return newest(input).compareTo(made) < 0;
    }

    private static FileTime newest(Path input) throws IOException {
        FileTime t = Files.getLastModifiedTime(input);
        if (Files.isDirectory(input)) {
            try (Stream<Path> s = Files.list(input)) {
                for (Path p : s.toList()) {
                    FileTime pt = Files.getLastModifiedTime(p);
                    if (pt.compareTo(t) > 0) {
                        t = pt;
                    }
                }
            }
        }
        return t;
    }
}
