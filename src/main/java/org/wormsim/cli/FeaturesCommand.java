package org.wormsim.cli;

import org.wormsim.base.ExitCode;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.base.AtomicFile;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.FeatureTables;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.base.Version;
import org.wormsim.io.WconReader;
import org.wormsim.skeleton.SkeletonSeries;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim features INPUT... [--id ID,...] --out DIR}: measures skeleton files, WCON files or
 * folders of them (docs/FEATURES.md), every worm of a WCON file its own clip ({@link ClipLoader}),
 * and writes, per clip, {@code <clip>.frames.csv} (with each frame's motion state),
 * {@code <clip>.events.csv} (its motion events) and {@code <clip>.summary.csv} (over the whole clip,
 * or with {@code --motion forward} over its forward stretches), and across clips {@code clips.csv},
 * {@code across_clips.csv} and {@code features.json} (version, inputs, WCON ids, metadata and custom
 * fields, features not computable, headline figures). An input that cannot be read is reported in
 * one line and the others go on.
 */
@Command(name = "features", mixinStandardHelpOptions = true,
        description = "Compute locomotion features from skeleton files, WCON files or folders of them.")
public final class FeaturesCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "INPUT",
            description = "*.skeleton.csv, skeleton.csv, *.wcon, *.wcon.zip, or a folder holding them (e.g. a simulate output)")
    private List<Path> inputs;

    @Option(names = "--id", split = ",", paramLabel = "ID", description = "only these worm ids of WCON inputs (default: every worm)")
    private List<String> ids = new ArrayList<>();

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output folder")
    private Path out;

    @picocli.CommandLine.Mixin
    private MotionOptions motion = new MotionOptions();

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<SkeletonInputs.Input> found = SkeletonInputs.resolve(inputs);
        List<FeatureTables.Named> done = new ArrayList<>();
        JsonNodeFactory jf = JsonNodeFactory.instance;
        ArrayNode clipsJson = jf.arrayNode();
        int failed = 0;
        ClipLoader loader = new ClipLoader(ids);
        for (SkeletonInputs.Input in : found) {
            List<ClipLoader.Clip> clips;
            try {
                clips = loader.load(in);
            } catch (InputException e) {
                err.println("wormsim: " + e.getMessage());
                failed++;
                continue;
            }
            for (ClipLoader.Clip c : clips) {
                SkeletonSeries s = c.series();
                ClipFeatures whole = FeatureExtractor.extract(s, motion.thresholds());
                FeatureTables.writeFrames(out.resolve(c.name() + ".frames.csv"), whole);
                FeatureTables.writeEvents(out.resolve(c.name() + ".events.csv"), whole);
                FeatureExtractor.Stretches m = motion.measure(s);
                if (m.features() == null) {
                    err.println("wormsim: " + motion.noForwardStretch(c)
                            + "; its frames and events are written, no summary");
                    failed++;
                    continue;
                }
                ClipFeatures f = m.features();
                FeatureTables.writeSummary(out.resolve(c.name() + ".summary.csv"), f);
                done.add(new FeatureTables.Named(c.name(), f));
                ObjectNode cj = clipJson(jf, c, f);
                if (motion.forwardOnly()) {
                    cj.put("measured_over", "forward stretches");
                    cj.put("forward_stretches", m.stretches().size());
                    cj.put("forward_seconds", m.seconds());
                }
                clipsJson.add(cj);
                stdout.println(headline(c.name(), f)
                        + (motion.forwardOnly() ? " (over " + MotionOptions.describe(m) + ")" : ""));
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
        err.flush();
        if (failed > 0) {
            return done.isEmpty() ? ExitCode.USAGE.code() : ExitCode.PARTIAL.code();
        }
        return 0;
    }

    private static ObjectNode clipJson(JsonNodeFactory jf, ClipLoader.Clip clip, ClipFeatures f) {
        SkeletonSeries s = clip.series();
        ObjectNode c = jf.objectNode();
        c.put("name", clip.name());
        c.put("input", clip.file().toString());
        if (clip.wormId() != null) {
            c.set("wcon", WconReader.describe(clip.wormId(), s.provenance()));
        }
        c.put("unit", s.unit().token());
        c.put("points", s.points());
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
        if (!f.notComputable().isEmpty()) {
            c.set("not_computable", Json.mapper().valueToTree(f.notComputable()));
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

    static String headline(String name, ClipFeatures f) {
        String u = f.unit().token();
        if (f.jointCount() == 0 && !f.notComputable().isEmpty()) {
            Map<String, Double> v = f.clipValues();
            double pauses = v.get("motion_paused_events");
            return String.format(Locale.ROOT, "%s: %d/%d frames, centroid only: speed %.1f %s/s, path %.1f %s, %s pauses"
                    + " (paused %.0f %% of the time); not computable: %s", name, f.okFrames(), f.frames().size(),
                    f.meanSpeedUmPerS(), u, v.get("distance_travelled_" + u), u,
                    Double.isNaN(pauses) ? "?" : String.valueOf((int) pauses),
                    100 * v.get("motion_paused_fraction"), String.join(", ", f.notComputable().keySet()));
        }
        String line = String.format(Locale.ROOT,
                "%s: %d/%d frames, forward velocity %.1f %s/s, amplitude %.1f %%, frequency %.3f Hz, wavelength %.2f L",
                name, f.okFrames(), f.frames().size(), f.meanForwardSpeedUmPerS(), u, f.amplitudePercent(),
                f.frequencyHz(), f.wavelengthBodyLengths());
        if (f.jointCount() == 24) {
            line += String.format(Locale.ROOT, ", mean |bend| J4-10 %.3f, J19-24 %.3f rad", f.meanAbsBendRad(4, 10),
                    f.meanAbsBendRad(19, 24));
        }
        return line;
    }

}
