package org.wormsim.fit;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.MotionThresholds;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.FeatureTables;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.replay.ReplayInput;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Reads fit targets (docs/FIT.md, "Targets"):
 * <ul>
 * <li>skeleton files and WCON ({@code *.skeleton.csv}, {@code *.wcon}, {@code *.wcon.zip}), optionally
 * restricted to frames {@code from:to} (inclusive frame indices), measured here by the feature code;
 * every worm of a WCON file is its own target, or only those of the ids given;</li>
 * <li>features summaries ({@code *.summary.csv} from {@code features} or {@code simulate});</li>
 * <li>literature values ({@link LiteratureTargets}), each optionally in its own medium.</li>
 * </ul>
 * The scale that normalises each difference (docs/FIT.md, "Objective"): a literature sd as given;
 * for a clip, the standard error of the clip's own estimate, from the n = 2 f T independent
 * half-waves it holds (f its frequency, T its duration) for each joint's sd of bend and of angular
 * velocity, σ/√(2n) (the standard error of a standard deviation); the standard error of the mean
 * of the autocorrelated per-frame series for amplitude and forward speed ({@link Precision}; from a
 * summary file, which has no series, σ/√n); and for frequency and wavelength, which a clip gives
 * once with no spread of its own, {@link #TRACKER_AGREEMENT} of the value. No clip scale is below
 * {@link #MODEL_ACCURACY} of the value.
 */
public final class Targets {
    /**
     * The relative scale of a clip's frequency and wavelength: 5 %, the order by which two
     * independent trackers disagree on the same frames (S1, frames 0–180: this pipeline 0.49 Hz and
     * 0.54 body lengths, ElegansBot's kymogram 0.53 Hz and 0.57; docs/FIT.md).
     */
    public static final double TRACKER_AGREEMENT = 0.05;
    /**
     * No clip feature is asked to match more closely than 2 % of its value: the simulator's own
     * numerical accuracy (halving or quartering the step changes speed, amplitude and bends by less,
     * docs/PHYSICS.md), below which a closer match means nothing.
     */
    public static final double MODEL_ACCURACY = 0.02;

    /** Forward stretches shorter than this are not measured with {@code --motion forward}, s. */
    public static final double MIN_FORWARD_S = 3;
    /** The scale of a path error, body lengths ({@link #path}). */
    public static final double PATH_SCALE_L = 0.1;

    /** How a skeleton or WCON target is scored ({@code --motion}). */
    public enum Scoring {
        /** By the features of all its frames. */
        ALL,
        /** By the features of its forward stretches of at least {@value #MIN_FORWARD_S} s. */
        FORWARD,
        /** By replaying its postures through the physics: the path error ({@link Feature#PATH}). */
        PATH,
        /** By its first turn event, against the model's own turn ({@link TurnTargets}). */
        TURN
    }

    /**
     * A target as given on the command line.
     *
     * @param file the file
     * @param fromFrame first frame index to use, or −1 for all
     * @param toFrame last frame index to use (inclusive), or −1 for all
     * @param scoring how a skeleton or WCON target is scored
     * @param ids the worm ids to take from a WCON target; empty for every worm
     */
    public record Spec(Path file, int fromFrame, int toFrame, Scoring scoring, List<String> ids) {
        public Spec {
            Objects.requireNonNull(scoring, "scoring");
            ids = List.copyOf(ids);
        }

        /** {@code from:to} as a frame range; null or empty for the whole file. */
        public static Spec of(Path file, String frames) {
            return of(file, frames, null, List.of());
        }

        /**
         * As {@link #of(Path, String)}, with {@code motion} {@code forward}, {@code path}, {@code turn} (or null /
         * {@code all}) and the worm ids to take from a WCON target.
         */
        public static Spec of(Path file, String frames, String motion, List<String> ids) {
            if (motion != null && !List.of("all", "forward", "path", "turn").contains(motion)) {
                throw new InputException("--motion " + motion + " (target " + file + "): expected all, forward, path or turn");
            }
            Scoring scoring = motion == null ? Scoring.ALL : Scoring.valueOf(motion.toUpperCase(Locale.ROOT));
            if (frames == null || frames.isBlank()) {
                return new Spec(file, -1, -1, scoring, ids);
            }
            String[] p = frames.split(":");
            try {
                int a = Integer.parseInt(p[0].trim());
                int b = Integer.parseInt(p[1].trim());
                if (p.length != 2 || a < 0 || b < a) {
                    throw new NumberFormatException();
                }
                return new Spec(file, a, b, scoring, ids);
            } catch (RuntimeException e) {
                throw new InputException("--frames " + frames + " (target " + file + "): expected from:to, 0 <= from <= to");
            }
        }

        boolean ranged() {
            return fromFrame >= 0;
        }
    }

    private Targets() {
    }

    /** The targets of {@code spec}: one per worm of a WCON file, else the one target of the file. */
    public static List<Target> loadAll(Spec spec) {
        if (spec.file().getFileName().toString().endsWith(".json") && Files.isRegularFile(spec.file())) {
            rejectRange(spec, "a literature file");
            return LiteratureTargets.load(spec.file());
        }
        if (!SkeletonInputs.isWcon(spec.file()) || !Files.isRegularFile(spec.file())) {
            return List.of(load(spec));
        }
        List<Target> out = new java.util.ArrayList<>();
        ClipLoader loader = new ClipLoader(spec.ids());
        for (ClipLoader.Clip c : loader.load(SkeletonInputs.resolve(List.of(spec.file())).get(0))) {
            out.add(clip(spec, c.name(), c.series()));
        }
        return out;
    }

    public static Target load(Spec spec) {
        Path f = spec.file();
        String name = f.getFileName().toString();
        IoProblem.requireFileOrFolder(f);
        if (!Files.isRegularFile(f)) {
            throw new InputException(f + ": target: no such file");
        }
        if (name.endsWith(".json")) {
            rejectRange(spec, "a literature file");
            List<Target> all = LiteratureTargets.load(f);
            if (all.size() != 1) {
                throw new InputException(f + ": holds " + all.size() + " points; read it with loadAll");
            }
            return all.get(0);
        }
        if (name.endsWith(".summary.csv")) {
            rejectRange(spec, "a features summary");
            return summary(f);
        }
        if (name.endsWith(".skeleton.csv") || name.equals("skeleton.csv") || SkeletonInputs.isWcon(f)) {
            return clip(spec, stem(f), SkeletonInputs.load(f));
        }
        throw new InputException(f + ": target must be a skeleton file (*.skeleton.csv), WCON (*.wcon), a features"
                + " summary (*.summary.csv) or literature values (*.json)");
    }

    private static void rejectRange(Spec spec, String what) {
        if (spec.ranged() || spec.scoring() != Scoring.ALL) {
            throw new InputException(spec.file() + ": --frames and --motion apply to skeleton and WCON targets, not to "
                    + what);
        }
    }

    private static Target clip(Spec spec, String name, SkeletonSeries all) {
        List<SkeletonFrame> frames = spec.ranged()
                ? all.frames().stream().filter(fr -> fr.index() >= spec.fromFrame() && fr.index() <= spec.toFrame()).toList()
                : all.frames();
        long ok = frames.stream().filter(SkeletonFrame::hasLine).count();
        String range = spec.ranged() ? "frames " + spec.fromFrame() + ":" + spec.toFrame() : "all frames";
        if (ok < 2) {
            throw new InputException(spec.file() + ": target has no usable frames (" + range + ": " + frames.size()
                    + " frames, " + ok + " with a skeleton)");
        }
        SkeletonSeries s = new SkeletonSeries(all.unit(), all.points(), all.fps(), all.segmentation(), all.provenance(), frames);
        if (spec.scoring() == Scoring.PATH) {
            return path(spec, name, s, range, ok);
        }
        if (spec.scoring() == Scoring.TURN) {
            return TurnTargets.of(spec.file().toString(), name, s, range);
        }
        ClipFeatures cf;
        if (spec.scoring() == Scoring.FORWARD) {
            FeatureExtractor.Stretches st = FeatureExtractor.forwardStretches(s, MotionThresholds.DEFAULT, MIN_FORWARD_S);
            if (st.features() == null) {
                throw new InputException(spec.file() + ": target " + name + " has no forward stretch of at least " + MIN_FORWARD_S
                        + " s (--motion forward)");
            }
            cf = st.features();
            range += String.format(Locale.ROOT, ", %d forward stretch%s (%.1f s)", st.stretches().size(),
                    st.stretches().size() == 1 ? "" : "es", st.seconds());
        } else {
            cf = FeatureExtractor.extract(s);
        }
        String frame = all.provenance().getOrDefault("frame_of_reference", "");
        boolean plate = frame.startsWith("plate");
        Map<Feature, String> unusable = new LinkedHashMap<>();
        if (!plate) {
            unusable.put(Feature.SPEED, "coordinates in the camera's frame, not the plate's (analyze --stage-motion)");
            unusable.put(Feature.SPEED_L, unusable.get(Feature.SPEED));
        } else if (all.unit() != LengthUnit.UM) {
            unusable.put(Feature.SPEED, "coordinates in pixels (no pixel size), so no speed in µm/s; it is compared in"
                    + " body lengths/s");
        } else {
            unusable.put(Feature.SPEED_L, "the clip has a pixel size: its speed is compared in µm/s");
        }
        int pieces = all.points() - 1;
        String seg = all.segmentation();
        int uniform = 0;
        if (seg.startsWith("uniform")) {
            uniform = pieces;
        } else if (!(seg.equals("table1") || seg.equals(org.wormsim.sim.MeasuredRun.SEGMENTATION)) || pieces != 25) {
            unusable.put(Feature.BEND, "segmentation '" + seg + "' with " + pieces + " pieces: a simulated worm cannot be cut alike");
            unusable.put(Feature.ANGULAR_VELOCITY, unusable.get(Feature.BEND));
        }
        String desc = String.format(Locale.ROOT, "%s, %d with a skeleton, %s, %s, %.4g frames/s", range, ok,
                all.unit().token(), plate ? "plate frame" : "camera frame", all.fps());
        return fromSummary(name, desc, Measures.Summary.of(cf), new Sampling(all.fps(), uniform), unusable, cf);
    }

    private static Target summary(Path f) {
        FeatureTables.Summary t = FeatureTables.readSummary(f);
        int joints = (int) t.frameStats().keySet().stream().filter(k -> k.startsWith("bend_j")).count();
        String unit = t.frameStats().containsKey("amplitude_pct") && t.frameStats().keySet().stream()
                .anyMatch(k -> k.startsWith("forward_velocity_um")) ? "um" : "px";
        double frames = t.clipValues().getOrDefault("frames", Double.NaN);
        double duration = t.clipValues().getOrDefault("duration_s", Double.NaN);
        double fps = (frames - 1) / duration;
        if (!(fps > 0) || !Double.isFinite(fps)) {
            throw new InputException(f + ": target summary has no usable frames (frames " + frames + ", duration_s " + duration + ")");
        }
        Map<Feature, String> unusable = new LinkedHashMap<>();
        unusable.put(Feature.SPEED, "a features summary does not record its frame of reference");
        unusable.put(Feature.SPEED_L, unusable.get(Feature.SPEED));
        if (joints != 24) {
            unusable.put(Feature.BEND, joints + " joints: a features summary does not record its segmentation, and only"
                    + " 24 joints are taken as Table 1");
            unusable.put(Feature.ANGULAR_VELOCITY, unusable.get(Feature.BEND));
        }
        String desc = String.format(Locale.ROOT, "features summary, %s, %.4g frames/s (from frames and duration), "
                + "joints taken as Table 1", unit, fps);
        return fromSummary(f.getFileName().toString().replace(".summary.csv", ""), desc,
                new Measures.Summary(t.frameStats(), t.clipValues(), unit, joints), new Sampling(fps, 0), unusable, null);
    }

    private static Target fromSummary(String name, String desc, Measures.Summary s, Sampling sampling,
            Map<Feature, String> unusable, ClipFeatures clip) {
        Map<Feature, double[]> m = Measures.of(s);
        Map<Feature, Goal> goals = new EnumMap<>(Feature.class);
        double f = m.get(Feature.FREQUENCY)[0];
        double duration = s.clipValue("duration_s");
        double halfWaves = Math.max(1, 2 * f * duration);
        String[] columns = {null, null, "amplitude_pct", "forward_velocity_" + s.unit() + "_per_s"};
        for (Feature feat : Feature.values()) {
            if (unusable.containsKey(feat) || !m.containsKey(feat)) {
                continue;
            }
            double[] v = m.get(feat);
            double[] scale = new double[v.length];
            String basis;
            switch (feat) {
                case FREQUENCY, WAVELENGTH -> {
                    scale[0] = TRACKER_AGREEMENT * v[0];
                    basis = "5 % of the value, the agreement of two trackers on one clip";
                }
                case SPEED_L -> {
                    double length = s.stat("length_" + s.unit()).mean();
                    scale[0] = clip == null ? s.stat(columns[Feature.SPEED.ordinal()]).sd() / length / Math.sqrt(halfWaves)
                            : Precision.standardErrorOfMean(series(clip, Feature.SPEED)) / length;
                    basis = "standard error of the mean over the clip's autocorrelated frames, over the mean length";
                }
                case AMPLITUDE, SPEED -> {
                    double[] series = clip == null ? null : series(clip, feat);
                    if (series != null) {
                        scale[0] = Precision.standardErrorOfMean(series);
                        basis = "standard error of the mean over the clip's autocorrelated frames";
                    } else {
                        scale[0] = s.stat(columns[feat.ordinal()]).sd() / Math.sqrt(halfWaves);
                        basis = String.format(Locale.ROOT, "sd over frames / √(%.1f half-waves)", halfWaves);
                    }
                }
                default -> {
                    for (int j = 0; j < v.length; j++) {
                        scale[j] = v[j] / Math.sqrt(2 * halfWaves);
                    }
                    basis = String.format(Locale.ROOT, "standard error of an sd from %.1f half-waves", halfWaves);
                }
            }
            for (int j = 0; j < v.length; j++) {
                scale[j] = Math.max(scale[j], MODEL_ACCURACY * Math.abs(v[j]));
            }
            if (!allFinite(v) || !allPositive(scale)) {
                unusable.put(feat, "not measurable in the target (" + describe(v) + ")");
                continue;
            }
            goals.put(feat, new Goal(v, scale, basis));
        }
        if (goals.isEmpty()) {
            throw new InputException(name + ": target offers no usable feature (" + unusable + ")");
        }
        return new Target(name, desc, goals, unusable, sampling, clip, null);
    }

    /**
     * A target scored by replaying its postures ({@link Feature#PATH}): its goal is a path error of
     * 0 on the scale {@value #PATH_SCALE_L} L.
     */
    private static Target path(Spec spec, String name, SkeletonSeries s, String range, long ok) {
        ReplayInput in = ReplayInput.of(spec.file(), s, s.fps());
        Map<Feature, Goal> goals = Map.of(Feature.PATH, Goal.scalar(0, PATH_SCALE_L,
                "0.1 L, near ElegansBot's 0.12 L on S1: a model as good as it scores about 1"));
        String desc = String.format(Locale.ROOT, "%s, %d with a skeleton, %d replayed (%d interpolated), %.4g frames/s,"
                + " scored by its path alone", range, ok, in.angles().size(), in.interpolated(), s.fps());
        return new Target(name, desc, goals, Map.of(), new Sampling(s.fps(), 0), null, in);
    }

    /** The per-frame series of a scalar feature of a clip. */
    private static double[] series(ClipFeatures c, Feature f) {
        return c.frames().stream().mapToDouble(fr -> f == Feature.AMPLITUDE ? fr.amplitudePercent() : fr.forwardVelocity())
                .toArray();
    }

    private static String stem(Path f) {
        String n = f.getFileName().toString();
        for (String suffix : new String[] {".skeleton.csv", ".wcon", ".json"}) {
            if (n.endsWith(suffix)) {
                return n.substring(0, n.length() - suffix.length());
            }
        }
        return n;
    }

    private static boolean allFinite(double[] v) {
        for (double x : v) {
            if (!Double.isFinite(x)) {
                return false;
            }
        }
        return true;
    }

    private static boolean allPositive(double[] v) {
        for (double x : v) {
            if (!(x > 0) || !Double.isFinite(x)) {
                return false;
            }
        }
        return true;
    }

    private static String describe(double[] v) {
        return v.length == 1 ? String.valueOf(v[0]) : v.length + " values";
    }
}
