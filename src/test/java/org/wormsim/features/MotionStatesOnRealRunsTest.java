package org.wormsim.features;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.report.FeaturesReport;
import org.wormsim.sim.HeadlessRun;
import org.wormsim.sim.ProgressListener;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Motion states on runs whose states are known, and on the real clips (docs/FEATURES.md, "Motion
 * states"); the Broekmans clip's turn event too ("Turn events").
 */
class MotionStatesOnRealRunsTest {
    private static final Path DATA = Path.of("data");

    @TempDir
    Path dir;

    /** {@code clip} analysed with {@code sets}, tagged automatically and cut into the body's Table 1 pieces. */
    private SkeletonSeries pipeline(String name, Path clip, String... sets) {
        return ClipPipeline.run(dir.resolve(name), clip, ClipPipeline.settings(sets), ClipPipeline.table1());
    }

    /**
     * The n2-agar worm reversing at 10 s and back at 20 s (cpg.reversals): after one wave period
     * of settling (the period λΔt, 2.02 s) at the start and at each flip, ≥ 90 % of the frames are
     * in the scheduled state, and the events start within half a period of each flip.
     */
    @Test
    void aSimulatedWormReversingOnScheduleIsForwardAndBackwardOnSchedule() throws Exception {
        Path out = dir.resolve("rev");
        HeadlessRun.run(ModelConfigs.loader().load("n2-agar", null, List.of("cpg.reversals=[10,20]")), 30, 25, null, out,
                false, false, ProgressListener.NONE);
        var cpg = ModelConfigs.loader().load("n2-agar", null, List.of()).cpg();
        double period = cpg.periodS();
        List<String> rows = Files.readAllLines(out.resolve("worm.frames.csv"));
        int checked = 0;
        int agree = 0;
        for (String r : rows.subList(1, rows.size())) {
            String[] c = r.split(",", -1);
            double t = Double.parseDouble(c[1]);
            double sinceFlip = t < 10 ? t : t < 20 ? t - 10 : t - 20;
            if (sinceFlip < period) {
                continue;
            }
            String expected = t >= 10 && t < 20 ? "backward" : "forward";
            checked++;
            agree += c[3].equals(expected) ? 1 : 0;
        }
        assertTrue(agree >= 0.9 * checked, agree + " of " + checked + " frames in the scheduled state");
        List<String> events = Files.readAllLines(out.resolve("worm.events.csv"));
        for (double flip : new double[] {10, 20}) {
            String to = flip == 10 ? "backward" : "forward";
            assertTrue(events.stream().skip(1).map(l -> l.split(",")).anyMatch(e -> e[0].equals(to)
                    && Math.abs(Double.parseDouble(e[3]) - flip) <= period / 2), to + " event near " + flip + " s: " + events);
        }
    }

    /**
     * The Broekmans clip S1, whole, on the plate: it crawls forward (frames 0–180 ≥ 90 % forward),
     * reverses, makes its omega turn and crawls forward again. The turn was established by looking
     * at the frames of the analyzer's overlay (analyze --overlay): at frame 338 the head has swept
     * back into a tight hook a few pixels from the body, at 341 it lies on the body (the analyzer
     * sees too short a line from here), through 374 the body is a closed loop, at 377 the head has
     * left the body again (an open J); so the body touches itself from frame 341 to 376. The turn
     * event must start and end within 0.25 s (8 frames: the longest interruption the states bridge)
     * of those frames, and be the clip's only one; so must the one omega turn event of {@link TurnEvents}.
     */
    @Test
    void theBroekmansWormCrawlsForwardThenTurnsOnceWhereTheFramesShowIt() throws Exception {
        SkeletonSeries s = pipeline("s1", DATA.resolve("broekmans-omega-turn/Video_S1_omega_turn.avi"),
                "input.roi=25,61,691,515", "stage.mode=on");
        ClipFeatures f = FeatureExtractor.extract(s);
        long forward = 0;
        for (int i = 0; i <= 180; i++) {
            forward += f.motion().get(i) == Motion.FORWARD ? 1 : 0;
        }
        assertTrue(forward >= 0.9 * 181, forward + " of 181 frames forward: " + f.events());
        List<MotionEvent> turns = f.events().stream().filter(e -> e.state() == Motion.TURN).toList();
        assertEquals(1, turns.size(), f.events().toString());
        double frame = 1 / s.fps();
        assertEquals(341 * frame, turns.get(0).startS(), 0.25, turns.toString());
        assertEquals(377 * frame, turns.get(0).endS(), 0.25, turns.toString());
        // and one omega turn event there (docs/FEATURES.md, "Turn events"), its headings measured around it
        List<TurnEvent> omega = TurnEvents.detect(s);
        System.out.println("S1 turn events: " + omega);
        assertEquals(1, omega.size(), omega.toString());
        assertEquals(TurnKind.OMEGA, omega.get(0).kind());
        assertEquals(341 * frame, omega.get(0).startS(), 0.25, omega.toString());
        assertEquals(377 * frame, omega.get(0).endS(), 0.25, omega.toString());
        assertTrue(Double.isFinite(omega.get(0).reorientationDeg()), omega.toString());

        // the clip up to the turn, measured over its forward stretch, against that stretch's frames alone
        // (the stretch runs a little past frame 180, where the worm slows: docs/FEATURES.md)
        MotionEvent stretch = f.events().stream().filter(e -> e.state() == Motion.FORWARD).findFirst().orElseThrow();
        assertTrue(stretch.startFrame() == 0 && stretch.endFrame() >= 180 && stretch.endFrame() < 340, stretch.toString());
        Path pre = dir.resolve("pre.skeleton.csv");
        Path first = dir.resolve("first.skeleton.csv");
        SkeletonFile.write(pre, cut(s, 340));
        SkeletonFile.write(first, cut(s, stretch.endFrame()));
        List<String> fwLines = new ArrayList<>();
        FeaturesReport.Outcome fw = new FeaturesReport(new ClipLoader(List.of()),
                new Measurement(MotionThresholds.DEFAULT, true, 3), dir.resolve("fw"))
                .run(SkeletonInputs.resolve(List.of(pre)), fwLines::add, e -> { });
        new FeaturesReport(new ClipLoader(List.of()), new Measurement(MotionThresholds.DEFAULT, false, 3), dir.resolve("alone"))
                .run(SkeletonInputs.resolve(List.of(first)), l -> { }, e -> { });
        assertEquals(0, fw.exitCode(), fwLines.toString());
        assertTrue(fwLines.get(0).contains("over 1 forward stretch"), fwLines.toString());
        for (String column : new String[] {"frequency_hz", "wavelength_body_lengths", "amplitude_pct_mean",
            "forward_velocity_px_per_s_mean"}) {
            double a = value(dir.resolve("fw/clips.csv"), column);
            double b = value(dir.resolve("alone/clips.csv"), column);
            assertEquals(b, a, 0.02 * Math.abs(b), column + ": forward stretch " + a + " vs its frames alone " + b);
            System.out.printf("S1 %s: forward stretch of frames 0-340 %.4f, frames 0-%d alone %.4f%n", column, a,
                    stretch.endFrame(), b);
        }
    }

    /**
     * Every frame of the wormpose sample and the Tierpsy test clip gets a state, and none is a turn
     * where the analyzer found a clean line that is not folded beyond crawling (end-to-end at least
     * 0.4 of the length).
     */
    @Test
    void cleanUncoiledFramesOfTheOtherClipsAreNeverTurns() {
        for (SkeletonSeries s : List.of(pipeline("wormpose", DATA.resolve("wormpose-sample/frames"), "input.fps=15"),
                pipeline("tierpsy", DATA.resolve("tierpsy-lowres/test.avi")))) {
            ClipFeatures f = FeatureExtractor.extract(s);
            assertEquals(s.frames().size(), f.motion().size());
            for (int i = 0; i < s.frames().size(); i++) {
                SkeletonFrame fr = s.frames().get(i);
                if (fr.ok() && endToEnd(fr.spine()) >= 0.4) {
                    assertTrue(f.motion().get(i) != Motion.TURN, "frame " + fr.index() + " is a clean line called a turn");
                }
            }
        }
    }

    private static double endToEnd(Spine sp) {
        return Math.hypot(sp.x(sp.size() - 1) - sp.x(0), sp.y(sp.size() - 1) - sp.y(0)) / sp.length();
    }

    private static SkeletonSeries cut(SkeletonSeries s, int lastFrame) {
        List<SkeletonFrame> kept = s.frames().stream().filter(f -> f.index() <= lastFrame).toList();
        return new SkeletonSeries(s.unit(), s.points(), s.fps(), s.segmentation(), s.provenance(), kept);
    }

    private static double value(Path clipsCsv, String column) throws Exception {
        List<String> l = Files.readAllLines(clipsCsv);
        List<String> header = List.of(l.get(0).split(","));
        return Double.parseDouble(l.get(1).split(",")[header.indexOf(column)]);
    }
}
