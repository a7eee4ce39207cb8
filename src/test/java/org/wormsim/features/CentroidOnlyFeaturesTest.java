package org.wormsim.features;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
 * Centroid-only features on a track whose speeds are known by construction: a point moving at
 * 120 µm/s, stopping, and moving again, 10 frames/s. With the default thresholds and L = 1000 µm,
 * a frame is paused when its speed over the 0.5 s velocity window (the frames within ±0.2 s) is at
 * most 25 µm/s; a window reaching k frame intervals into the motion sees 12k µm in 0.4 s, at least
 * 30 µm/s, so exactly the frames whose window lies inside the stop are paused.
 */
class CentroidOnlyFeaturesTest {
    /** x = 120 µm/s · (min(t, 2) + max(0, t − 2 − stop)), 10 frames/s, 0 … 6 s. */
    private static SkeletonSeries stopAndGo(LengthUnit unit, double stopS) {
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i <= 60; i++) {
            double t = i / 10.0;
            double x = 120 * (Math.min(t, 2) + Math.max(0, t - 2 - stopS));
            frames.add(SkeletonFrame.ok(i, t, Spine.of(new double[] {x, 50})));
        }
        return new SkeletonSeries(unit, 1, 10, "centroid", Map.of(), frames);
    }

    @Test
    void centroidOnlyDataGivesSpeedPathAndPausesAndNamesTheRestNotComputable() {
        ClipFeatures f = FeatureExtractor.extract(stopAndGo(LengthUnit.UM, 2));

        assertEquals(120, f.frames().get(10).speed(), 1e-9);
        assertEquals(0, f.frames().get(30).speed(), 1e-9);
        assertEquals(480, f.distanceTravelledUm(), 1e-9, "2 s at 120 µm/s, twice");
        assertEquals(480, f.netDisplacementUm(), 1e-9);
        assertEquals(1, f.clipValues().get("motion_paused_events"));
        // the stop spans t = 2 … 4 s: windows inside it are those of frames 22 … 38
        assertEquals(17 / 61.0, f.clipValues().get("motion_paused_fraction"), 1e-12);
        assertEquals(Motion.PAUSED, f.motion().get(30));
        assertEquals(Motion.UNKNOWN, f.motion().get(21), "30 µm/s over its window: not paused");
        assertEquals(Motion.UNKNOWN, f.motion().get(10), "no head: moving, direction unknown");
        assertEquals(0, f.eventCount(Motion.FORWARD));
        for (String k : List.of("motion_forward_fraction", "motion_backward_events", "motion_turn_fraction")) {
            assertTrue(Double.isNaN(f.clipValues().get(k)), k);
            assertTrue(f.notComputable().containsKey(k), k);
        }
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
        ClipFeatures f = FeatureExtractor.extract(stopAndGo(LengthUnit.PX, 2));

        assertEquals(480, f.distanceTravelledUm(), 1e-9);
        assertTrue(f.notComputable().containsKey("motion_paused_events"));
        assertTrue(Double.isNaN(f.clipValues().get("motion_paused_events")));
        assertEquals(Motion.UNKNOWN, f.motion().get(30));
    }

    /**
     * A stop of 0.7 s leaves 4 frames (0.4 s) whose window lies inside it, under the 0.5 s an event
     * needs; a stop of 0.8 s leaves 5 (0.5 s), one pause.
     */
    @Test
    void aPauseShorterThanHalfASecondIsNoPause() {
        ClipFeatures brief = FeatureExtractor.extract(stopAndGo(LengthUnit.UM, 0.7));
        ClipFeatures pause = FeatureExtractor.extract(stopAndGo(LengthUnit.UM, 0.8));

        assertEquals(0, brief.clipValues().get("motion_paused_events"));
        assertEquals(Motion.UNKNOWN, brief.motion().get(23));
        assertEquals(1, pause.clipValues().get("motion_paused_events"));
        assertEquals(5, pause.motion().stream().filter(m -> m == Motion.PAUSED).count());
    }
}
