package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class PlaybackClockTest {
    @Test
    void runningTargetAdvancesBySpeedTimesWallTime() {
        PlaybackClock c = new PlaybackClock(0.001, 0.25);
        assertEquals(0.016, c.target(0.016, 0), 1e-12);
        c.faster();
        assertEquals(2.0, c.speed());
        assertEquals(0.016 + 0.032, c.target(0.016, 0.016), 1e-12);
    }

    @Test
    void targetNeverRunsFurtherAheadThanTheLagLimit() {
        PlaybackClock c = new PlaybackClock(0.001, 0.25);
        assertEquals(0.25, c.target(5.0, 0), 1e-12);
        assertEquals(0.35, c.target(5.0, 0.1), 1e-12);
    }

    @Test
    void pausedClockHoldsAndSingleStepAdvancesExactlyOneStep() {
        PlaybackClock c = new PlaybackClock(0.01, 0.25);
        c.togglePause();
        assertTrue(c.paused());
        assertEquals(1.0, c.target(0.5, 1.0), 1e-12);
        c.singleStep();
        c.singleStep();
        assertEquals(1.02, c.target(0.5, 1.0), 1e-12);
        assertEquals(1.02, c.target(0.5, 1.02), 1e-12);
    }

    @Test
    void stepWhileRunningPausesFirst() {
        PlaybackClock c = new PlaybackClock(0.01, 0.25);
        c.singleStep();
        assertTrue(c.paused());
        assertEquals(0.51, c.target(0.1, 0.5), 1e-12);
    }

    @Test
    void speedStaysWithinItsLadder() {
        PlaybackClock c = new PlaybackClock(0.01, 0.25);
        for (int i = 0; i < 20; i++) {
            c.slower();
        }
        assertEquals(0.05, c.speed());
        for (int i = 0; i < 20; i++) {
            c.faster();
        }
        assertEquals(16.0, c.speed());
    }
}
