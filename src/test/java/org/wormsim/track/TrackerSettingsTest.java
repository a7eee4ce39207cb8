package org.wormsim.track;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/** The tracker's settings and records reject bad values, naming the field; frames must come in order. */
class TrackerSettingsTest {
    private static void rejects(String field, Supplier<?> make) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, make::get);
        assertTrue(e.getMessage().contains(field), "message names " + field + ": " + e.getMessage());
    }

    @Test
    void settingsOutOfRangeAreRejectedNamingTheField() {
        rejects("maxStepPx", () -> new Tracker.Settings(0, 3, 1.5, 0.5, 0.5));
        rejects("maxStepPx", () -> new Tracker.Settings(Double.NaN, 3, 1.5, 0.5, 0.5));
        rejects("maxMissingFrames", () -> new Tracker.Settings(10, -1, 1.5, 0.5, 0.5));
        rejects("mergeAreaRatio", () -> new Tracker.Settings(10, 3, 1.0, 0.5, 0.5));
        rejects("partAreaFraction", () -> new Tracker.Settings(10, 3, 1.5, 0, 0.5));
        rejects("partAreaFraction", () -> new Tracker.Settings(10, 3, 1.5, 1, 0.5));
        rejects("ambiguityMargin", () -> new Tracker.Settings(10, 3, 1.5, 0.5, -0.1));
    }

    @Test
    void recordsOutOfRangeAreRejectedNamingTheField() {
        Box b = new Box(0, 0, 4, 4);
        rejects("box", () -> new Detection(null, 1, 1, 10, false));
        rejects("xPx", () -> new Detection(b, Double.NaN, 1, 10, false));
        rejects("areaPx", () -> new Detection(b, 1, 1, 0, false));
        rejects("trackId", () -> new Placement(0, 0, Role.ALONE));
        rejects("detection", () -> new Placement(1, -1, Role.ALONE));
        rejects("lastFrame", () -> new Track(1, 5, 4, TrackStart.APPEARED, TrackEnd.LOST, 0));
    }

    @Test
    void framesOutOfOrderAreRejected() {
        Tracker tracker = new Tracker(new Tracker.Settings(10, 3, 1.5, 0.5, 0.5));
        tracker.next(3, List.of());
        rejects("frame", () -> tracker.next(3, List.of()));
    }
}
