package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.microscope.GroundTruth;
import org.wormsim.model.BodyState;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.FrameSampler;
import org.wormsim.sim.HeadlessRun;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Recording;
import org.wormsim.sim.RunOutput;
import org.wormsim.sim.Simulation;
import org.wormsim.sim.SkeletonRecorder;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;

class HeadlessSceneTest {
    private final WormConfig config = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR"));

    /** The real planar engine driven by the CPG. */
    private Simulation simulation() {
        return new Simulation(Engines.create(config), new CpgController(config.cpg()), config.numerics());
    }

    private String skeletonFile(List<BodyState> states) {
        GroundTruth g = new GroundTruth();
        for (int i = 0; i < states.size(); i++) {
            g.addMicrometres(i, states.get(i));
        }
        return SkeletonFile.format(g.series(LengthUnit.UM, config.body().segmentCount() + 1, 25, Map.of()));
    }

    @Test
    void headlessSceneRecordsTheSameStatesAndSkeletonFileAsAPlainLoop() {
        int frames = FrameSampler.frameCount(3.0, 25);
        List<BodyState> plain = new ArrayList<>();
        try (Simulation sim = simulation()) {
            new FrameSampler(sim, 25, frames, (i, s) -> plain.add(s)).runToEnd();
        }
        List<BodyState> headless = new ArrayList<>();
        try (Simulation sim = simulation()) {
            HeadlessScene.run(new FrameSampler(sim, 25, frames, (i, s) -> headless.add(s)));
        }
        assertEquals(76, plain.size());
        assertEquals(plain.size(), headless.size());
        for (int f = 0; f < plain.size(); f++) {
            BodyState a = plain.get(f);
            BodyState b = headless.get(f);
            assertEquals(a.timeS(), b.timeS(), 0.0);
            for (int i = 0; i < a.segmentCount(); i++) {
                double[] pa = new double[7];
                double[] pb = new double[7];
                for (int c = 0; c < 7; c++) {
                    pa[c] = a.pose(i, c);
                    pb[c] = b.pose(i, c);
                }
                assertArrayEquals(pa, pb, 0.0, "frame " + f + " segment " + i);
            }
            for (int k = 0; k < a.jointCount(); k++) {
                assertEquals(a.dvAngle(k), b.dvAngle(k), 0.0);
                assertEquals(a.dvRate(k), b.dvRate(k), 0.0);
            }
        }
        assertEquals(skeletonFile(plain), skeletonFile(headless));
        assertNotEquals(plain.get(10).dvAngle(0), plain.get(60).dvAngle(0), "the body moves");
    }

    @Test
    void headlessSceneWritesTheSameSkeletonFileAsTheSimulatorsRecorder() {
        SkeletonRecorder recorder = new SkeletonRecorder(2.0, 10);
        Recording plain;
        try (Simulation sim = simulation()) {
            plain = recorder.run(sim, p -> { });
        }
        List<BodyState> headless = new ArrayList<>();
        try (Simulation sim = simulation()) {
            HeadlessScene.run(new FrameSampler(sim, 10, recorder.frameCount(), (i, s) -> headless.add(s)));
        }
        int points = config.body().segmentCount() + 1;
        String expected = SkeletonFile.format(new SkeletonSeries(LengthUnit.UM, points, 10, "table1", Map.of(),
                plain.frames()));
        GroundTruth g = new GroundTruth();
        for (int i = 0; i < headless.size(); i++) {
            g.addMicrometres(i, headless.get(i));
        }
        assertEquals(expected, SkeletonFile.format(g.series(LengthUnit.UM, points, 10, Map.of())));
    }

    @Test
    void headlessSceneGivesTheHeadlessRunsSkeletonRows(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("run");
        HeadlessRun.run(ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR")), 2, 10, null, out, false,
                false, ProgressListener.NONE);
        List<BodyState> headless = new ArrayList<>();
        try (Simulation sim = simulation()) {
            HeadlessScene.run(new FrameSampler(sim, 10, FrameSampler.frameCount(2, 10), (i, st) -> headless.add(st)));
        }
        GroundTruth g = new GroundTruth();
        for (int i = 0; i < headless.size(); i++) {
            g.addMicrometres(i, headless.get(i));
        }
        String mine = SkeletonFile.format(g.series(LengthUnit.UM, config.body().segmentCount() + 1, 10, Map.of()));
        assertEquals(rows(Files.readString(out.resolve(RunOutput.SKELETON))), rows(mine));
    }

    /** The table of a skeleton file: from its column header on (the provenance lines differ). */
    private static String rows(String file) {
        return file.substring(file.indexOf("\nframe,t,status") + 1);
    }

    @Test
    void simulationFailureInsideTheHeadlessLoopReachesTheCaller() {
        try (Simulation sim = simulation()) {
            FrameSampler bad = new FrameSampler(sim, 25, 10, (i, s) -> {
                if (i == 3) {
                    throw new IllegalStateException("boom at frame 3");
                }
            });
            IllegalStateException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalStateException.class,
                    () -> HeadlessScene.run(bad));
            assertEquals("boom at frame 3", e.getMessage());
        }
    }
}
