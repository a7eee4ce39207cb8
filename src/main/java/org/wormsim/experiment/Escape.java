package org.wormsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.clip.ClipAnalysis;
import org.wormsim.clip.ClipProgress;
import org.wormsim.clip.HeadTagging;
import org.wormsim.clip.Skeletonization;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.FrameFeatures;
import org.wormsim.features.Motion;
import org.wormsim.features.MotionEvent;
import org.wormsim.features.TurnEvent;
import org.wormsim.features.TurnEvents;
import org.wormsim.fit.TurnSchedule;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Cpg;
import org.wormsim.model.WormConfig;
import org.wormsim.replay.ReplayInput;
import org.wormsim.replay.ReplayRun;
import org.wormsim.report.Plots;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The escape sequence, reversal → omega turn → forward, of the model against the Broekmans clip S1
 * (data/broekmans-omega-turn): S1 is analysed (stage motion on, head tagged automatically, Table 1
 * skeletons) and measured by the feature code; the model is run with a reversal and a turn of its
 * own ({@code cpg.reversals}, {@code cpg.omegaTurns}) at the times S1's motion states give (the
 * reversal where S1's starts, the turn's forward wave where it ends, as {@code fit --motion turn}
 * runs it), and the
 * two are compared by the timing of their states, the turn's bend depth (the largest angle the
 * line turns through along any stretch of it, as {@link TurnEvents} measures it) and the
 * reorientation (the heading of travel over {@value #HEADING_WINDOW_S} s after the turn minus that
 * over as long before it; the model's turn ends when it has passed the tail). S1's postures are also replayed along its real path on the base model and
 * on the default film, beside ElegansBot's published figure on the same kymogram (quoted:
 * {@value #ELEGANSBOT_MEAN_L} L mean, {@value #ELEGANSBOT_END_L} L at the end; Chung, Chang &amp; Kim,
 * eLife RP92562, 2024). Needs the shared clip at its path relative to the working directory.
 */
final class Escape implements Experiment {
    static final Path S1 = Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi");
    static final double ELEGANSBOT_MEAN_L = 0.12;
    static final double ELEGANSBOT_END_L = 0.23;
    static final double HEADING_WINDOW_S = 2;
    private SkeletonSeries s1;

    @Override
    public String name() {
        return "escape";
    }

    @Override
    public String claim() {
        return "the model's reversal, turn and forward crawl against S1's, and S1's postures replayed along its real path";
    }

    @Override
    public String defaultPreset() {
        return "n2-agar";
    }

    @Override
    public List<Variant> variants(WormConfig base) {
        s1 = analyseS1();
        ClipFeatures f = FeatureExtractor.extract(s1);
        List<TurnEvent> turns = TurnEvents.detect(s1);
        if (turns.isEmpty()) {
            throw new InputException(S1 + ": no turn event found; experiment escape compares the model's with it");
        }
        // as a turn target runs it (fit --motion turn)
        TurnSchedule sc = TurnSchedule.of(f, turns.get(0), s1.frames().get(s1.frames().size() - 1).timeS());
        Map<String, Double> s = new LinkedHashMap<>();
        s.put("reversal_s", sc.reversalS());
        s.put("turn_s", sc.turnStartS(base));
        return List.of(new Variant("model", s, sc.applyTo(base)));
    }

    @Override
    public MeasuredRun.Plan plan(Variant v, MeasuredRun.Plan base) {
        return new MeasuredRun.Plan(s1.frames().get(s1.frames().size() - 1).timeS(), 1e-6, s1.fps(), 0);
    }

    @Override
    public Map<String, Double> analyse(List<Outcome> outcomes, Path dir) throws IOException {
        ClipFeatures real = FeatureExtractor.extract(s1);
        Map<String, Double> f = new LinkedHashMap<>();
        double reversal = first(real, Motion.BACKWARD);
        double turn = first(real, Motion.TURN);
        List<TurnEvent> turns = TurnEvents.detect(s1);
        f.put("s1_reversal_s", reversal);
        f.put("s1_turn_s", turn);
        f.put("s1_turn_events", (double) turns.size());
        f.put("s1_turn_depth_deg", turns.isEmpty() ? Double.NaN : turns.get(0).bendDepthDeg());
        f.put("s1_reorientation_deg", reorientation(real, turn, after(real, turn)));
        Outcome m = outcomes.get(0);
        ClipFeatures model = m.features();
        double mTurn = model == null ? Double.NaN : m.variant().settings().get("turn_s");
        Cpg cpg = m.variant().config().cpg();
        double duration = cpg.turn().durationS() + (cpg.weights().size() - 1) * cpg.intervalMs() / 1000;
        f.put("model_reversal_s", model == null ? Double.NaN : first(model, Motion.BACKWARD));
        f.put("model_turn_state_s", model == null ? Double.NaN : first(model, Motion.TURN));
        List<TurnEvent> modelTurns = model == null ? List.of() : TurnEvents.detect(m.measured());
        f.put("model_turn_events", model == null ? Double.NaN : modelTurns.size());
        f.put("model_turn_event_s", modelTurns.isEmpty() ? Double.NaN : modelTurns.get(0).startS());
        f.put("model_turn_depth_deg", model == null ? Double.NaN : maxDepth(model, mTurn, mTurn + duration));
        // the heading before: of the reversal, up to the turn's forward wave
        f.put("model_reorientation_deg", model == null ? Double.NaN
                : reorientation(model, mTurn + cpg.turn().forwardAfterS(), mTurn + duration));
        f.put("s1_crawl_depth_deg", maxDepth(real, 0, reversal));
        f.put("model_crawl_depth_deg", model == null ? Double.NaN : maxDepth(model, 0, first(model, Motion.BACKWARD)));
        ReplayInput in = ReplayInput.of(S1, s1, s1.fps());
        ReplayRun.Measured onBase = ReplayRun.replay(m.variant().config(), in, p -> { });
        ReplayRun.Measured onFilm = ReplayRun.replay(ModelConfigs.defaults(), in, p -> { });
        f.put("replay_base_mean_L", onBase.path().meanAlignedL());
        f.put("replay_base_end_L", onBase.path().endAlignedL());
        f.put("replay_default_film_mean_L", onFilm.path().meanAlignedL());
        f.put("replay_default_film_end_L", onFilm.path().endAlignedL());
        f.put("elegansbot_mean_L", ELEGANSBOT_MEAN_L);
        f.put("elegansbot_end_L", ELEGANSBOT_END_L);
        Plots.lines("S1's centroid path and its replays (after the best rigid alignment)", "x, body lengths",
                "y, body lengths", List.of(series("S1", in.centroids()), series("replay, base model", onBase.path().aligned()),
                        series("replay, default film", onFilm.path().aligned())), false, dir.resolve("path.png"));
        Plots.lines("Bend depth over time", "time, s", "bend depth, °", List.of(depthSeries("S1", real),
                depthSeries("model", model)), false, dir.resolve("bend_depth.png"));
        SkeletonFile.write(dir.resolve("s1.skeleton.csv"), s1);
        return f;
    }

    /** S1 through the clip pipeline, in a folder deleted afterwards. */
    private static SkeletonSeries analyseS1() {
        if (!Files.isRegularFile(S1)) {
            throw new InputException(S1 + ": experiment escape needs the shared clip; run it from the repository's folder");
        }
        try {
            Path tmp = Files.createTempDirectory("wormsim-escape");
            try {
                AnalyzerConfig cfg = AnalyzerConfig.loader().load(null, List.of("input.roi=25,61,691,515", "stage.mode=on"));
                Path body = new ClipAnalysis(cfg, false, false, ClipProgress.NONE).run(S1, tmp.resolve("body")).centreLineFile();
                new HeadTagging().auto(body, false);
                new Skeletonization(Segmentation.table1(ModelConfigs.defaults().body()), tmp.resolve("sk"), false).run(body);
                try (var files = Files.list(tmp.resolve("sk"))) {
                    return SkeletonFile.read(files.filter(p -> p.toString().endsWith(SkeletonFile.SUFFIX)).findFirst()
                            .orElseThrow());
                }
            } finally {
                AtomicFile.deleteTree(tmp);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static double first(ClipFeatures f, Motion state) {
        return f.events().stream().filter(e -> e.state() == state).mapToDouble(MotionEvent::startS).findFirst()
                .orElse(Double.NaN);
    }

    /** The end of the first turn state starting at {@code start}, s. */
    private static double after(ClipFeatures f, double start) {
        return f.events().stream().filter(e -> e.state() == Motion.TURN && e.startS() >= start - 1e-9)
                .mapToDouble(MotionEvent::endS).findFirst().orElse(Double.NaN);
    }

    /** Heading of travel over {@value #HEADING_WINDOW_S} s after {@code to} minus that over as long before {@code from}, degrees. */
    private static double reorientation(ClipFeatures f, double from, double to) {
        double before = heading(f, from - HEADING_WINDOW_S, from);
        double after = heading(f, to, to + HEADING_WINDOW_S);
        return Math.toDegrees(Math.IEEEremainder(after - before, 2 * Math.PI));
    }

    private static double heading(ClipFeatures f, double from, double to) {
        FrameFeatures a = nearest(f, from);
        FrameFeatures b = nearest(f, to);
        return Math.atan2(b.cy() - a.cy(), b.cx() - a.cx());
    }

    private static FrameFeatures nearest(ClipFeatures f, double t) {
        FrameFeatures best = null;
        for (FrameFeatures x : f.frames()) {
            if (Double.isFinite(x.cx()) && (best == null || Math.abs(x.timeS() - t) < Math.abs(best.timeS() - t))) {
                best = x;
            }
        }
        return best;
    }

    /** The largest angle the line turns through along any stretch of joints, over frames in [from, to), degrees. */
    private static double maxDepth(ClipFeatures f, double from, double to) {
        double best = Double.NaN;
        for (FrameFeatures x : f.frames()) {
            if (x.timeS() >= from && x.timeS() < to && x.hasLine()) {
                double d = depth(x);
                best = Double.isNaN(best) || d > best ? d : best;
            }
        }
        return best;
    }

    private static double depth(FrameFeatures x) {
        double[] b = x.bendRad();
        double best = 0;
        for (int i = 0; i < b.length; i++) {
            double sum = 0;
            for (int j = i; j < b.length; j++) {
                sum += b[j];
                best = Math.max(best, Math.abs(sum));
            }
        }
        return Math.toDegrees(best);
    }

    private static Plots.Series series(String name, List<double[]> p) {
        return new Plots.Series(name, p.stream().mapToDouble(q -> q[0]).toArray(), p.stream().mapToDouble(q -> q[1]).toArray());
    }

    private static Plots.Series depthSeries(String name, ClipFeatures f) {
        List<FrameFeatures> fr = f == null ? List.of() : f.frames();
        return new Plots.Series(name, fr.stream().mapToDouble(FrameFeatures::timeS).toArray(),
                fr.stream().mapToDouble(x -> x.hasLine() ? depth(x) : Double.NaN).toArray());
    }
}
