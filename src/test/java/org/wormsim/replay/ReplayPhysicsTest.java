package org.wormsim.replay;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.control.BendTrack;
import org.wormsim.features.Posture;
import org.wormsim.io.Kymogram;
import org.wormsim.io.ModelConfigs;
import org.wormsim.microscope.PostureMotion;
import org.wormsim.model.BodyState;
import org.wormsim.model.Engine;
import org.wormsim.model.LyingPose;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.Spine;

/**
 * The physics of a replay, against what resistive-force theory derives for a body whose shape is
 * prescribed: in a viscous medium without inertia the body moves so that the drag on it sums to
 * zero force and torque. So with equal drag along and across the body the centroid cannot move at
 * all (Σ c v dl = c · L · v_centroid = 0), and with the agar's or a fluid's anisotropy the body moves
 * as the kinematic placement of {@link PostureMotion} (an independent implementation of that
 * balance, one drag point per segment) predicts, within 2 %.
 */
class ReplayPhysicsTest {
    private static final double FPS = 25;
    /** Travelling wave: 1.5 rad of total curvature per wavelength of 0.65 L, 0.5 Hz, head to tail. */
    private static final double FREQ_HZ = 0.5;

    private static List<double[]> travellingWave(int frames, int joints) {
        List<double[]> rows = new ArrayList<>();
        for (int f = 0; f < frames; f++) {
            double t = f / FPS;
            double[] a = new double[joints];
            for (int j = 0; j < joints; j++) {
                double s = (j + 1.0) / (joints + 1);
                a[j] = 0.25 * Math.sin(2 * Math.PI * (s / 0.65 - FREQ_HZ * t));
            }
            rows.add(a);
        }
        return rows;
    }

    private static List<double[]> replayCentroids(WormConfig c, List<double[]> rows) {
        BendTrack track = new BendTrack(rows, FPS, c.body());
        List<double[]> out = new ArrayList<>();
        try (Simulation sim = Simulation.replaying(Engines.create(c), track, new LyingPose(0, 0, Math.PI, track.frame(0)),
                c.numerics())) {
            for (int f = 0; f < rows.size(); f++) {
                sim.advanceTo(f / FPS);
                out.add(centroid(sim.state()));
            }
        }
        return out;
    }

    /** The arc-length centroid (the drag per unit length is uniform), µm. */
    private static double[] centroid(BodyState s) {
        Posture p = Posture.of(Spine.of(s.planarPointsUm()));
        return new double[] {p.cx(), p.cy()};
    }

    private static WormConfig config(String engine, String... sets) {
        return ModelConfigs.loader().load(null, Engine.named(engine), null, List.of(sets));
    }

    @ParameterizedTest
    @ValueSource(strings = {"planar", "ode"})
    void withEqualDragAlongAndAcrossTheReplayedWaveGoesNowhere(String engine) {
        WormConfig c = config(engine, "environment.film.axialDragNsPerM2=0.22");
        List<double[]> p = replayCentroids(c, travellingWave(101, 24));
        double moved = Math.hypot(p.get(100)[0] - p.get(0)[0], p.get(100)[1] - p.get(0)[1]);
        double length = c.body().lengthUm();
        System.out.printf("isotropic drag, %s: centroid moved %.2e L in 4 s%n", engine, moved / length);
        // the planar engine's step places the chain from its mid-body segment, with a position error of
        // ½(ωh)² times the distance from it per step (docs/PHYSICS.md §8.2): about 10⁻³ L over 4 s here
        assertTrue(moved < 3e-3 * length, engine + ": moved " + moved + " µm");
    }

    @ParameterizedTest
    @CsvSource({"planar, AGAR", "ode, AGAR", "planar, FLUID", "ode, FLUID"})
    void inEveryMediumTheReplayedWaveMovesAsResistiveForceTheoryPredicts(String engine, String medium, @TempDir Path dir)
            throws IOException {
        WormConfig c = config(engine, "environment.medium=" + medium);
        List<double[]> rows = travellingWave(101, 24);
        List<double[]> p = replayCentroids(c, rows);
        double[] resampledFirst = BendTrack.resample(rows.get(0), c.body());
        assertEquals(24, resampledFirst.length);
        List<BodyState> rft = PostureMotion.states(kymogram(rows, dir), c.body(), 1, FPS,
                PostureMotion.dragAnisotropy(c.environment(), c.body()));
        double sim = Math.hypot(p.get(100)[0] - p.get(0)[0], p.get(100)[1] - p.get(0)[1]);
        double[] a = centroid(rft.get(0));
        double[] b = centroid(rft.get(100));
        double want = Math.hypot(b[0] - a[0], b[1] - a[1]);
        System.out.printf("%s, %s: replay moves %.1f µm in 4 s, resistive-force placement %.1f µm (%.1f %%)%n",
                medium, engine, sim, want, 100 * (sim / want - 1));
        assertEquals(want, sim, 0.02 * want);
    }

    /** {@code rows} as a kymogram CSV in {@code dir}, read back. */
    static Kymogram kymogram(List<double[]> rows, Path dir) throws IOException {
        StringBuilder b = new StringBuilder("frame");
        for (int j = 0; j < rows.get(0).length; j++) {
            b.append(String.format(Locale.ROOT, ",joint%02d", j + 1));
        }
        b.append('\n');
        for (int f = 0; f < rows.size(); f++) {
            b.append(f);
            for (double v : rows.get(f)) {
                b.append(',').append(v);
            }
            b.append('\n');
        }
        Path file = dir.resolve("wave.csv");
        Files.writeString(file, b);
        return Kymogram.read(file, 100_000);
    }
}
