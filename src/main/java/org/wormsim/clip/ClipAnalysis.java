package org.wormsim.clip;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.base.FrameRange;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.base.OutputLock;
import org.wormsim.base.Version;
import org.wormsim.batch.BatchItem;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.video.FrameSource;
import org.wormsim.video.OverlayWriter;

/**
 * Analyses clips (video files or image folders) into their outputs ({@link ClipOutputs}): the
 * frames are decoded, prepared and analysed on three threads ({@link FramePipeline}), the plate
 * position of each is tracked when the camera moves ({@link StageTracking}), and the centre lines
 * are written with their provenance (analyzer version, polarity, stage motion, the resolved
 * settings). Each output is written atomically and the centre-line file last, so a centre-line file
 * that exists is complete; a clip whose centre-line file records the input's present content (size
 * and SHA-256), the same settings and analyzer version is up to date and skipped.
 */
public final class ClipAnalysis {
    /** What became of one clip. */
    public record Outcome(Path input, int frames, Map<FrameStatus, Integer> counts, boolean wormFrames, Path centreLineFile,
            String stageNote) {
        /**
         * {@code INPUT: N frames: ok n, ... -> CENTRELINE_FILE[; notes]}; on a plate of several
         * worms the counts are of worm-frames (each worm's frames from its first to its last),
         * {@code INPUT: N frames, M worm-frames: ok n, ...}.
         */
        public String line() {
            StringBuilder b = new StringBuilder().append(input).append(": ").append(frames).append(" frames");
            if (wormFrames) {
                b.append(", ").append(counts.values().stream().mapToInt(Integer::intValue).sum()).append(" worm-frames");
            }
            b.append(':');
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

    private final AnalyzerConfig config;
    private final String settingsJson;
    private final boolean overlay;
    private final boolean wconZip;
    private final ClipProgress progress;

    /**
     * @param config the resolved settings
     * @param overlay whether each clip also gets an overlay of what the analyzer saw
     * @param wconZip whether the WCON output is zipped
     * @param progress told of each clip's frames
     */
    public ClipAnalysis(AnalyzerConfig config, boolean overlay, boolean wconZip, ClipProgress progress) {
        this.config = config;
        this.overlay = overlay;
        this.wconZip = wconZip;
        this.progress = progress;
        try {
            this.settingsJson = Json.mapper().writer().without(SerializationFeature.INDENT_OUTPUT).writeValueAsString(config);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("settings cannot be written as JSON", e);
        }
    }

    /** Output base name of an input: its file name without extension (a folder's own name). */
    public static String baseName(Path input) {
        return ClipOutputs.baseName(input);
    }

    /** Throws when two different inputs would write outputs of the same name into one folder. */
    public static void requireDistinctNames(List<Path> inputs) {
        Map<String, Path> names = new HashMap<>();
        for (Path in : inputs) {
            Path prev = names.put(baseName(in), in);
            if (prev != null && !prev.toAbsolutePath().normalize().equals(in.toAbsolutePath().normalize())) {
                throw new InputException(in + ": its outputs would overwrite those of " + prev + " (same name)");
            }
        }
    }

    /** Clip {@code input} as a batch item writing into {@code outDir}: skipped while its outputs are up to date. */
    public BatchItem item(Path input, Path outDir) {
        ClipOutputs out = outputs(input, outDir);
        return new BatchItem() {
            @Override
            public String id() {
                return input.toString();
            }

            @Override
            public boolean upToDate() throws IOException {
                return out.upToDate(settingsJson);
            }

            @Override
            public String skippedLine() {
                return input + ": up to date, skipped (" + out.centreLineFile() + "; --force redoes it)";
            }

            @Override
            public String run() throws IOException {
                return ClipAnalysis.this.run(input, outDir).line();
            }
        };
    }

    /** Analyses clip {@code input} into {@code outDir}, replacing its outputs there, with its outputs locked. */
    public Outcome run(Path input, Path outDir) throws IOException {
        ClipOutputs out = outputs(input, outDir);
        try (OutputLock lock = out.lock()) {
            return analyse(input, out);
        }
    }

    private Outcome analyse(Path input, ClipOutputs out) throws IOException {
        out.removeLeftovers();
        AnalyzerConfig.Input in = config.input();
        FrameRange range = in.frames();
        try (FrameSource src = FrameSource.open(input, in.roi(), in.hasFps() ? in.fps() : Double.NaN, range)) {
            String content = out.inputContent();
            double fps = in.hasFps() ? in.fps() : src.nativeFps();
            FrameAnalyzer analyzer = new FrameAnalyzer(config, src.roi());
            int expected = src.expectedFrames() < 0 ? -1
                    : (range.toEnd() ? src.expectedFrames() : Math.min(src.expectedFrames(), range.to() + 1)) - range.from();
            progress.start(out.name(), expected);
            boolean[] sizesDiffer = {false};
            List<CentreLineFrame> frames;
            try (StageTracking stage = StageTracking.forClip(input, config)) {
                String[] coilNote = {""};
                if (!config.plate().single()) {
                    return plate(input, out, src, analyzer, stage, fps, content);
                }
                try (OverlayWriter ow = overlay ? new OverlayWriter(out.overlayPath(), out.imageFolder(), fps, src.roi()) : null) {
                    frames = FramePipeline.run(src, analyzer, stage, (f, a, line) -> {
                        if (f.frameWidth() > 0 && (f.frameWidth() != src.width() || f.frameHeight() != src.height())) {
                            sizesDiffer[0] = true;
                        }
                        if (ow == null) {
                            return;
                        }
                        if (a == null) {
                            ow.write(f.index(), f.image(), null, null, null, FrameStatus.DECODE_ERROR.token());
                        } else {
                            ow.write(f.index(), f.image(), a.mask(), a.maskBox(), line.pathPx(), line.status().token());
                        }
                    }, progress, coilNote);
                    if (frames.isEmpty()) {
                        throw new InputException(input + ": no frames");
                    }
                    progress.finish();
                    if (!stage.measured()) {
                        frames = frames.stream().map(CentreLineFrame::withoutStage).toList();
                    }
                    CentreLineRecording rec = new CentreLineRecording(input.toAbsolutePath().normalize().toString(),
                            src.width(), src.height(), src.roi(), fps, in.hasPixelSize() ? in.umPerPx() : Double.NaN,
                            provenance(analyzer, stage, sizesDiffer[0], content), frames, null);
                    out.writeWcon(rec);
                    if (ow != null) {
                        ow.commit();
                    }
                    CentreLineFile.write(out.centreLineFile(), rec);
                }
                Map<FrameStatus, Integer> counts = new EnumMap<>(FrameStatus.class);
                for (CentreLineFrame f : frames) {
                    counts.merge(f.status(), 1, Integer::sum);
                }
                return new Outcome(input, frames.size(), counts, false, out.centreLineFile(), join(stage.note(), coilNote[0]));
            }
        }
    }

    /** The plate path ({@link PlateAnalysis}): every worm of the clip with its identity. */
    private Outcome plate(Path input, ClipOutputs out, FrameSource src, FrameAnalyzer analyzer, StageTracking stage,
            double fps, String content) throws IOException {
        AnalyzerConfig.Input in = config.input();
        try (OverlayWriter ow = overlay ? new OverlayWriter(out.overlayPath(), out.imageFolder(), fps, src.roi()) : null) {
            PlateAnalysis.Result r = new PlateAnalysis(config, out, progress).run(src, analyzer, stage, fps, ow,
                    (frames, extra) -> {
                        if (frames.isEmpty()) {
                            throw new InputException(input + ": no frames");
                        }
                        Map<String, String> prov = provenance(analyzer, stage, false, content);
                        prov.putAll(extra);
                        return new CentreLineRecording(input.toAbsolutePath().normalize().toString(), src.width(),
                                src.height(), src.roi(), fps, in.hasPixelSize() ? in.umPerPx() : Double.NaN, prov,
                                stage.measured() ? frames : frames.stream().map(CentreLineFrame::withoutStage).toList(),
                                null);
                    });
            int n = r.worms().get(0).frames().size();
            return new Outcome(input, n, r.counts(), r.worms().size() > 1, out.centreLineFile(), join(r.note(), stage.note()));
        }
    }

    private static String join(String a, String b) {
        return a.isEmpty() || b.isEmpty() ? a + b : a + "; " + b;
    }

    private ClipOutputs outputs(Path input, Path outDir) {
        return new ClipOutputs(input, outDir, overlay, wconZip, !config.plate().single());
    }

    /** How the clip was analysed, in the order the centre-line file's header gives it. */
    private Map<String, String> provenance(FrameAnalyzer analyzer, StageTracking stage, boolean sizesDiffer,
            String content) {
        Map<String, String> prov = new LinkedHashMap<>();
        prov.put("analyzer", "wormsim " + Version.get());
        prov.put("polarity", analyzer.wormIsLight() ? "light worm on dark field" : "dark worm on light field");
        if (sizesDiffer) {
            prov.put("frame_size_note", "images differ in size; frame_size is the first one's and each path"
                    + " is in its own image's pixels");
        }
        if (!stage.note().isEmpty()) {
            prov.put("stage_motion", stage.note() + (stage.measured()
                    ? "; phase correlation against a reference frame, worms masked; plate = image + stage" : ""));
        }
        prov.put("settings", settingsJson);
        prov.put(ClipOutputs.INPUT_CONTENT, content);
        return prov;
    }
}
