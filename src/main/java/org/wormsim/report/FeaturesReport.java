package org.wormsim.report;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Consumer;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.ExitCode;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.base.Version;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.Measurement;
import org.wormsim.features.MotionSource;
import org.wormsim.features.TurnEvent;
import org.wormsim.features.TurnEvents;
import org.wormsim.features.TurnKind;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.FeatureTables;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.WconReader;

/**
 * Measures skeleton and WCON inputs (every worm of a WCON file its own clip, {@link ClipLoader})
 * into feature tables: per clip {@code <clip>.frames.csv} (with each frame's motion state),
 * {@code <clip>.events.csv} (its motion and turn events) and {@code <clip>.summary.csv} (over the
 * whole clip, or over its forward stretches), and across clips {@code clips.csv},
 * {@code across_clips.csv} and {@code features.json} (version, inputs, WCON ids, metadata and custom
 * fields, features not computable, headline figures, turn counts). An input that cannot be read is
 * reported and the others go on.
 */
public final class FeaturesReport {
    /**
     * What was measured.
     *
     * @param clips clips with a summary
     * @param failed inputs or clips that could not be measured
     */
    public record Outcome(int clips, int failed) {
        /** 0 when all were measured, 1 when some, 2 when none. */
        public int exitCode() {
            return failed == 0 ? ExitCode.OK.code() : clips == 0 ? ExitCode.USAGE.code() : ExitCode.PARTIAL.code();
        }
    }

    private final ClipLoader loader;
    private final Measurement measurement;
    private final Path out;

    /**
     * @param loader reads the inputs as clips (and takes the WCON ids asked for)
     * @param measurement how each clip is measured
     * @param out the output folder
     */
    public FeaturesReport(ClipLoader loader, Measurement measurement, Path out) {
        this.loader = loader;
        this.measurement = measurement;
        this.out = out;
    }

    /**
     * Measures {@code inputs}; each clip's headline goes to {@code lines}, each failure's one-line
     * reason to {@code failures}.
     */
    public Outcome run(List<SkeletonInputs.Input> inputs, Consumer<String> lines, Consumer<String> failures)
            throws IOException {
        List<FeatureTables.Named> done = new ArrayList<>();
        JsonNodeFactory jf = JsonNodeFactory.instance;
        ArrayNode clipsJson = jf.arrayNode();
        int failed = 0;
        for (SkeletonInputs.Input in : inputs) {
            List<ClipLoader.Clip> clips;
            try {
                clips = loader.load(in);
            } catch (InputException e) {
                failures.accept(e.getMessage());
                failed++;
                continue;
            }
            for (ClipLoader.Clip c : clips) {
                SkeletonSeries s = c.series();
                ClipFeatures whole = FeatureExtractor.extract(s, measurement.thresholds());
                FeatureTables.writeFrames(out.resolve(c.name() + ".frames.csv"), whole);
                List<TurnEvent> turns = TurnEvents.detect(s, whole.motionSource() == MotionSource.CENTROID);
                FeatureTables.writeEvents(out.resolve(c.name() + ".events.csv"), whole, turns);
                FeatureExtractor.Stretches m = measurement.measure(s, whole);
                if (m.features() == null) {
                    failures.accept(noForwardStretch(c, measurement) + "; its frames and events are written, no summary");
                    failed++;
                    continue;
                }
                ClipFeatures f = m.features();
                FeatureTables.writeSummary(out.resolve(c.name() + ".summary.csv"), f);
                done.add(new FeatureTables.Named(c.name(), f));
                ObjectNode cj = clipJson(jf, c, f, turns);
                if (measurement.forwardOnly()) {
                    cj.put("measured_over", "forward stretches");
                    cj.put("forward_stretches", m.stretches().size());
                    cj.put("forward_seconds", m.seconds());
                }
                clipsJson.add(cj);
                lines.accept(headline(c.name(), f, turns)
                        + (measurement.forwardOnly() ? " (over " + Measurement.describe(m) + ")" : ""));
            }
        }
        if (!done.isEmpty()) {
            FeatureTables.writeClips(out.resolve("clips.csv"), done);
            FeatureTables.writeAcrossClips(out.resolve("across_clips.csv"), done);
            ObjectNode root = jf.objectNode();
            root.put("software", "wormsim");
            root.put("version", Version.get());
            root.put("command", "features");
            root.set("clips", clipsJson);
            root.put("failed_inputs", failed);
            AtomicFile.writeJson(out.resolve("features.json"), root);
        }
        return new Outcome(done.size(), failed);
    }

    /** Why {@code clip} has no features with forward stretches only: one line naming it and its file. */
    static String noForwardStretch(ClipLoader.Clip clip, Measurement m) {
        return clip.name() + " (" + clip.file() + "): no forward stretch of at least " + m.minForwardS()
                + " s (--motion forward)";
    }

    private static ObjectNode clipJson(JsonNodeFactory jf, ClipLoader.Clip clip, ClipFeatures f,
            List<TurnEvent> turns) {
        SkeletonSeries s = clip.series();
        ObjectNode c = jf.objectNode();
        c.put("name", clip.name());
        c.put("input", clip.file().toString());
        if (clip.wormId() != null) {
            c.set("wcon", WconReader.describe(clip.wormId(), s.provenance()));
        }
        c.put("unit", s.unit().token());
        c.put("points", s.points());
        c.put("motion_source", f.motionSource().name().toLowerCase(Locale.ROOT));
        c.put("segmentation", s.segmentation());
        c.put("fps", s.fps());
        f.clipValues().forEach((k, v) -> {
            if (Double.isFinite(v)) {
                c.put(k, v);
            } else {
                c.putNull(k);
            }
        });
        putFinite(c, "mean_forward_velocity", f.meanForwardSpeedUmPerS());
        putFinite(c, "mean_amplitude_pct", f.amplitudePercent());
        putFinite(c, "mean_length", f.meanLengthUm());
        Map<String, String> missing = new LinkedHashMap<>(f.notComputable());
        if (s.centroidOnly()) {
            missing.put("turn_events", "centroid-only data: no centre line");
        } else {
            ObjectNode n = c.putObject("turn_events");
            for (TurnKind k : TurnKind.values()) {
                n.put(k.token(), turns.stream().filter(e -> e.kind() == k).count());
            }
        }
        if (!missing.isEmpty()) {
            c.set("not_computable", Json.mapper().valueToTree(missing));
        }
        return c;
    }

    private static void putFinite(ObjectNode c, String k, double v) {
        if (Double.isFinite(v)) {
            c.put(k, v);
        } else {
            c.putNull(k);
        }
    }

    /** The clip's headline figures in one line. */
    private static String headline(String name, ClipFeatures f, List<TurnEvent> turns) {
        String u = f.unit().token();
        if (f.jointCount() == 0 && !f.notComputable().isEmpty()) {
            Map<String, Double> v = f.clipValues();
            double pauses = v.get("motion_paused_events");
            return String.format(Locale.ROOT, "%s: %d/%d frames, centroid only: speed %.1f %s/s, path %.1f %s, %s pauses"
                    + " (paused %.0f %% of the time); not computable: %s", name, f.lineFrames(), f.frames().size(),
                    f.meanSpeedUmPerS(), u, v.get("distance_travelled_" + u), u,
                    Double.isNaN(pauses) ? "?" : String.valueOf((int) pauses),
                    100 * v.get("motion_paused_fraction"), String.join(", ", f.notComputable().keySet()));
        }
        List<String> fittedParts = new ArrayList<>();
        for (FrameStatus s : List.of(FrameStatus.COILED, FrameStatus.REFITTED)) {
            if (f.frames(s) > 0) {
                fittedParts.add(f.frames(s) + " " + s.token());
            }
        }
        String fitted = fittedParts.isEmpty() ? "" : " (" + String.join(", ", fittedParts) + ")";
        String speed = f.motionSource() == MotionSource.BODY_WAVE ? "forward velocity unknown"
                : String.format(Locale.ROOT, "forward velocity %.1f %s/s", f.meanForwardSpeedUmPerS(), u);
        String line = String.format(Locale.ROOT,
                "%s: %d/%d frames%s, %s, amplitude %.1f %%, frequency %.3f Hz, wavelength %.2f L",
                name, f.lineFrames(), f.frames().size(), fitted, speed, f.amplitudePercent(), f.frequencyHz(),
                f.wavelengthBodyLengths());
        if (f.jointCount() == 24) {
            line += String.format(Locale.ROOT, ", mean |bend| J4-10 %.3f, J19-24 %.3f rad", f.meanAbsBendRad(4, 10),
                    f.meanAbsBendRad(19, 24));
        }
        long omega = turns.stream().filter(e -> e.kind() == TurnKind.OMEGA).count();
        return line + String.format(Locale.ROOT, ", turns %d omega %d delta; motion states from %s", omega,
                turns.size() - omega, f.motionSource().description());
    }

}
