package org.wormsim.features;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Motion states and centroid-only features on tracks whose speeds are known by construction: a
 * point moving at 120 µm/s, stopping for 2 s and moving again; the sliding sine worm head first
 * and reversed.
 */
class MotionTest {
    /** x = 120 µm/s · (min(t, 2) + max(0, t − 4)), 10 frames/s, 0 … 6 s. */
    private static SkeletonSeries stopAndGo(LengthUnit unit) {
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i <= 60; i++) {
            double t = i / 10.0;
            double x = 120 * (Math.min(t, 2) + Math.max(0, t - 4));
            frames.add(SkeletonFrame.ok(i, t, Spine.of(new double[] {x, 50})));
        }
        return new SkeletonSeries(unit, 1, 10, "centroid", Map.of(), frames);
    }

    @Test
    void centroidOnlyDataGivesSpeedPathAndPausesAndNamesTheRestNotComputable() {
        ClipFeatures f = FeatureExtractor.extract(stopAndGo(LengthUnit.UM));

        assertEquals(120, f.frames().get(10).speed(), 1e-9);
        assertEquals(0, f.frames().get(30).speed(), 1e-9);
        assertEquals(480, f.distanceTravelledUm(), 1e-9, "2 s at 120 µm/s, twice");
        assertEquals(480, f.netDisplacementUm(), 1e-9);
        assertEquals(1, f.clipValues().get("pause_count"));
        // frames 21 … 39 have both neighbours at rest: speed 0 < 2.5 % of 1000 µm per s
        assertEquals(19 / 61.0, f.clipValues().get("paused_fraction"), 1e-12);
        assertEquals(Motion.State.PAUSED, f.motion(30));
        assertEquals(Motion.State.MOVING, f.motion(10), "no head: moving, direction unknown");
        assertTrue(Double.isNaN(f.clipValues().get("forward_fraction")));
        assertTrue(Double.isNaN(f.clipValues().get("frequency_hz")));
        assertTrue(Double.isNaN(f.clipValues().get("wave_direction")));
        assertTrue(Double.isNaN(f.amplitudePercent()));
        for (String k : List.of("amplitude_pct", "frequency_hz", "forward_velocity_um_per_s", "bend_jKK_rad")) {
            assertTrue(f.notComputable().containsKey(k), k);
        }
        assertEquals(0, f.jointCount());
    }

    @Test
    void centroidOnlyPixelsHaveNoLengthToScaleTheThresholds() {
        ClipFeatures f = FeatureExtractor.extract(stopAndGo(LengthUnit.PX));

        assertEquals(480, f.distanceTravelledUm(), 1e-9);
        assertTrue(f.notComputable().containsKey("pause_count"));
        assertTrue(Double.isNaN(f.clipValues().get("pause_count")));
        assertNull(f.motion(30));
    }

    @Test
    void aSlidingWormMovesForwardAndReversedItMovesBackward() {
        SyntheticWorm worm = new SyntheticWorm(1000, 20, 0.6, 0.4);
        SkeletonSeries ahead = worm.series(10, 51, SyntheticWorm.table1());
        List<SkeletonFrame> rev = ahead.frames().stream()
                .map(fr -> SkeletonFrame.ok(fr.index(), fr.timeS(), fr.spine().reversed())).toList();
        SkeletonSeries back = new SkeletonSeries(LengthUnit.UM, ahead.points(), 10, "test", Map.of(), rev);

        ClipFeatures f = FeatureExtractor.extract(ahead);
        ClipFeatures b = FeatureExtractor.extract(back);

        assertTrue(worm.forwardSpeed() > Motion.MOVING * 1000, "168 µm/s is above 5 % of 1000 µm per s");
        assertEquals(1, f.clipValues().get("forward_fraction"), 1e-12);
        assertEquals(0, f.clipValues().get("pause_count"));
        assertEquals(1, b.clipValues().get("backward_fraction"), 1e-12);
    }

    @Test
    void aStopShorterThanHalfASecondIsNoPause() {
        double[] t = new double[20];
        double[] speed = new double[20];
        double[] fwd = new double[20];
        for (int i = 0; i < 20; i++) {
            t[i] = i * 0.1;
            speed[i] = i >= 8 && i < 12 ? 0 : 100;
            fwd[i] = speed[i];
        }

        Motion.Result r = Motion.of(t, speed, fwd, 1000, true);

        assertEquals(0, r.pauses(), "4 frames at 10/s: 0.4 s");
        assertNull(r.states()[9]);
        assertEquals(Motion.State.FORWARD, r.states()[0]);
    }
}
