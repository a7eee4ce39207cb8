package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class StateBoundsTest {
    @Test
    void aCrawlingWormIsWithinBounds() {
        assertDoesNotThrow(() -> StateBounds.checkSegment(30, 0, 4e-3, -1e-3, 2e-4, -1e-4));
        assertDoesNotThrow(() -> StateBounds.checkBend(30, 3, "D/V", -0.4, 2.0));
    }

    @Test
    void aPointFasterThanAnyWormMotionStopsTheRunNamingThePart() {
        SimulationFailure f = assertThrows(SimulationFailure.class,
                () -> StateBounds.checkSegment(6.8, 18, 1e-3, 0, 0.3, 0));
        assertTrue(f.getMessage().contains("t = 6.8000 s") && f.getMessage().contains("segment S19")
                && f.getMessage().contains("diverged"), f.getMessage());
    }

    @Test
    void aPointFartherThanItCouldHaveMovedStopsTheRun() {
        assertThrows(SimulationFailure.class, () -> StateBounds.checkSegment(1, 1, 0.2, 0, 0, 0));
        assertDoesNotThrow(() -> StateBounds.checkSegment(10, 1, 0.2, 0, 0, 0));
    }

    @Test
    void aBendBeyondPiIsABodyFoldedThroughItself() {
        SimulationFailure f = assertThrows(SimulationFailure.class, () -> StateBounds.checkBend(7, 18, "D/V", 3.3, 0));
        assertTrue(f.getMessage().contains("joint J19") && f.getMessage().contains("folds through itself"), f.getMessage());
        assertThrows(SimulationFailure.class, () -> StateBounds.checkBend(7, 0, "D/V", Double.NaN, 0));
        assertThrows(SimulationFailure.class, () -> StateBounds.checkBend(7, 0, "D/V", 0.1, Double.POSITIVE_INFINITY));
    }
}
