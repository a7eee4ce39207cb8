package org.wormsim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.junit.jupiter.api.Test;
import org.wormsim.control.CpgController;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Film;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The simulator issue's acceptance checks on the default worm, through the product's own path
 * (engine from the config, fixed-step loop, skeleton recorder, the feature code that measures
 * filmed worms). The ranges are the issue's, from real-worm data and the paper.
 */
class DefaultWormTest {
    private static final WormConfig DEFAULTS = ModelConfigs.defaults();
    private static final double FPS = 25;

    private static ClipFeatures run(WormConfig cfg, double seconds) {
        try (Simulation sim = new Simulation(Engines.create(cfg), new CpgController(cfg.cpg()), cfg.numerics())) {
            Recording rec = new SkeletonRecorder(seconds, FPS).run(sim, ProgressListener.NONE);
            assertTrue(rec.complete(), () -> String.valueOf(rec.failure()));
            return FeatureExtractor.extract(new SkeletonSeries(LengthUnit.UM, cfg.body().segmentCount() + 1, FPS,
                    "simulated joints", Map.of(), rec.frames()));
        }
    }

    /**
     * The paper's worm crawls head first at a real N2 speed (104–180 µm/s, docs/MODEL.md §6) with the
     * clock's frequency 1/(λΔt) (within the extractor's 1 %), its bend falling from the front to the
     * tail as the original describes. Its amplitude is not in the real range (10.7 % against
     * 19.27 ± 2.34 %): docs/VALIDATION.md §3 shows why (the friction ratio), and the n2-agar preset
     * closes it (N2AgarPresetTest).
     */
    @Test
    void papersWormCrawlsHeadFirstAtARealSpeedAndTheClocksFrequency() {
        ClipFeatures f = run(DEFAULTS, 30);
        String all = "speed " + f.meanForwardSpeedUmPerS() + " µm/s, amplitude " + f.amplitudePercent()
                + " %, frequency " + f.frequencyHz() + " Hz";
        assertTrue(f.meanForwardSpeedUmPerS() >= 104 && f.meanForwardSpeedUmPerS() <= 180, all);
        assertTrue(f.netDisplacementUm() > 0.5 * f.distanceTravelledUm(), "moves steadily, not in circles: " + all);
        assertTrue(f.waveDirection() > 0, "body wave must run head to tail: " + all);
        double clock = 1000 / (DEFAULTS.cpg().wavelengthJoints() * DEFAULTS.cpg().intervalMs());
        assertEquals(clock, f.frequencyHz(), 0.01 * clock, all);
        assertTrue(f.meanAbsBendRad(19, 24) < f.meanAbsBendRad(4, 10),
                "tail bends " + f.meanAbsBendRad(19, 24) + " vs front " + f.meanAbsBendRad(4, 10));
    }

    @Test
    void quarterStepChangesSpeedByUnder3AndAmplitudeAndBendsByUnder5Percent() {
        Numerics n = DEFAULTS.numerics();
        ClipFeatures a = run(DEFAULTS, 30);
        ClipFeatures b = run(DEFAULTS.withNumerics(new Numerics(n.engine(), n.stepMs() / 4, n.controlIntervalMs())), 30);
        assertEquals(b.meanForwardSpeedUmPerS(), a.meanForwardSpeedUmPerS(), 0.03 * b.meanForwardSpeedUmPerS());
        assertEquals(b.amplitudePercent(), a.amplitudePercent(), 0.05 * b.amplitudePercent());
        for (int j = 1; j <= 24; j++) {
            assertEquals(b.meanAbsBendRad(j), a.meanAbsBendRad(j), 0.05 * b.meanAbsBendRad(j), "joint " + j);
        }
    }

    /**
     * Resistive-force theory: with isotropic drag an undulating body in the overdamped limit has no
     * net thrust (the drag of every piece opposes its own velocity whatever its direction), so the
     * worm makes (nearly) no progress; thrust comes from the anisotropy alone.
     */
    @Test
    void isotropicDragLeavesUnderATenthOfTheProgress() {
        ClipFeatures aniso = run(DEFAULTS, 20);
        Film f = DEFAULTS.environment().film();
        Film iso = new Film(f.lateralDragNsPerM2(), f.lateralDragNsPerM2(), f.adhesionNPerM());
        ClipFeatures isotropic = run(DEFAULTS.withEnvironment(DEFAULTS.environment().withFilm(iso)), 20);
        assertTrue(Math.abs(isotropic.netDisplacementUm()) < 0.1 * aniso.netDisplacementUm(),
                "isotropic " + isotropic.netDisplacementUm() + " µm vs anisotropic " + aniso.netDisplacementUm() + " µm");
    }

    @Test
    void sixtySecondsStayFiniteJoinedAndOnThePlane() {
        Body body = DEFAULTS.body();
        try (Simulation sim = new Simulation(Engines.create(DEFAULTS), new CpgController(DEFAULTS.cpg()),
                DEFAULTS.numerics())) {
            for (int frame = 1; frame <= 600; frame++) {
                sim.advanceTo(frame * 0.1);
                BodyState s = sim.state();
                for (int i = 0; i < body.segmentCount(); i++) {
                    double r = body.segment(i).radiusUm();
                    for (int c = 0; c < 7; c++) {
                        assertTrue(Double.isFinite(s.pose(i, c)), "segment " + (i + 1) + " at " + s.timeS());
                    }
                    assertEquals(r, s.pose(i, 2), 0.05 * r, "segment " + (i + 1) + " off the plane at " + s.timeS());
                }
                for (int k = 0; k < body.jointCount(); k++) {
                    double gap = gap(s, body, k);
                    double limit = 0.01 * Math.min(body.segment(k).lengthUm(), body.segment(k + 1).lengthUm());
                    assertTrue(gap < limit, "joint " + (k + 1) + " gap " + gap + " µm at " + s.timeS());
                }
            }
        }
    }

    /**
     * Horizontal distance between segment k's posterior face centre and segment k+1's anterior face
     * centre, µm (boxes of different radius resting on the agar have their axes at different heights).
     */
    private static double gap(BodyState s, Body body, int k) {
        double[] a = faceCentre(s, k, +0.5 * body.segment(k).lengthUm());
        double[] b = faceCentre(s, k + 1, -0.5 * body.segment(k + 1).lengthUm());
        return Math.hypot(a[0] - b[0], a[1] - b[1]);
    }

    /** Centre plus {@code along} times the body x axis (head → tail) rotated by the segment's quaternion. */
    private static double[] faceCentre(BodyState s, int i, double along) {
        double w = s.pose(i, 3);
        double x = s.pose(i, 4);
        double y = s.pose(i, 5);
        double z = s.pose(i, 6);
        double ax = 1 - 2 * (y * y + z * z);
        double ay = 2 * (x * y + w * z);
        double az = 2 * (x * z - w * y);
        return new double[] {s.pose(i, 0) + along * ax, s.pose(i, 1) + along * ay, s.pose(i, 2) + along * az};
    }
}
