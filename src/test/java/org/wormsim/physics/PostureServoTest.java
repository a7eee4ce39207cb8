package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.control.BendTrack;
import org.wormsim.io.Kymogram;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodyState;
import org.wormsim.model.Engine;
import org.wormsim.model.LyingPose;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;

/**
 * Both engines lay a body in a given pose and then hold its joints to a measured posture sequence
 * with the {@link PostureServo}: S1's kymogram (ElegansBot's measurement of a real worm crawling,
 * reversing and turning, 32 frames/s) played for its first 200 frames.
 */
class PostureServoTest {
    private static final Path KYMOGRAM = Path.of("data/broekmans-omega-turn/kymogram_omega-turn.csv");

    private static WormConfig config(String engine) {
        return ModelConfigs.loader().load(null, Engine.named(engine), null, List.of());
    }

    @ParameterizedTest
    @ValueSource(strings = {"planar", "ode"})
    void aPlacedBodyLiesWhereThePoseSaysWithItsBends(String engine) {
        WormConfig c = config(engine);
        double[] bends = new double[24];
        for (int k = 0; k < bends.length; k++) {
            bends[k] = 0.3 * Math.sin(k / 3.0);
        }
        LyingPose pose = new LyingPose(120, -40, 0.7, bends);
        try (WormPhysics w = Engines.create(c)) {
            w.place(pose);
            BodyState s = w.snapshot();
            assertEquals(120, s.point(0, 0), 1e-6);
            assertEquals(-40, s.point(0, 1), 1e-6);
            double[] phi = pose.segmentDirectionsRad();
            double l0 = c.body().segment(0).lengthUm();
            assertEquals(120 + l0 * Math.cos(phi[0]), s.point(1, 0), 1e-6, "first joint along the first segment");
            for (int k = 0; k < bends.length; k++) {
                assertEquals(bends[k], s.dvAngle(k), 1e-9, "joint " + (k + 1));
            }
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"planar", "ode"})
    void theServoHoldsEveryJointToTheReplayedBendWithinAMilliradian(String engine) {
        WormConfig c = config(engine);
        Kymogram k = Kymogram.read(KYMOGRAM, 1000);
        List<double[]> rows = new java.util.ArrayList<>();
        for (int f = 0; f < 200; f++) {
            rows.add(k.angles(f));
        }
        BendTrack track = new BendTrack(rows, 32, c.body());
        double worst = 0;
        double largest = 0;
        try (WormPhysics w = Engines.create(c)) {
            w.place(new LyingPose(0, 0, Math.PI, track.frame(0)));
            double h = c.numerics().stepS();
            for (int step = 1; step * h <= track.durationS(); step++) {
                double[] want = track.bendsAt(step * h);
                w.stepPosed(want);
                BodyState s = w.snapshot();
                for (int j = 0; j < want.length; j++) {
                    worst = Math.max(worst, Math.abs(s.dvAngle(j) - want[j]));
                    largest = Math.max(largest, Math.abs(want[j]));
                    assertEquals(0, s.lrAngle(j), 1e-3, "L/R bend of joint " + (j + 1));
                }
            }
        }
        System.out.printf("%s: largest replayed bend %.2f rad, worst tracking error %.2e rad%n", engine, largest, worst);
        assertTrue(worst < 1e-3, engine + ": worst tracking error " + worst + " rad");
    }
}
