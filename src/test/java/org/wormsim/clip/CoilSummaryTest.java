package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The coil summary line: a coiled frame's cost is its own fits' CPU over the coiled frames, apart from the thin-end refits. */
class CoilSummaryTest {
    @Test
    void aCoiledFramesCostLeavesTheRefitsOut() {
        // 3 coil frames (2 kept, 1 rejected), 6 fits of 10 ms; 3 refits of one 4 ms fit each
        CoilResolution.Summary s = new CoilResolution.Summary(2, 3, 1, 9, 72_000_000L, 3, 60_000_000L);
        assertEquals("coils: 2 coiled, 3 refitted for a thin or jumped end, 1 unresolved (9 fits, 8.0 ms CPU a fit, 20.0 ms a coiled frame,"
                + " 4.0 ms a refit)", s.note());
    }

    @Test
    void withoutRefitsOnlyTheCoiledFramesCostIsShownAndSumsAddUp() {
        CoilResolution.Summary a = new CoilResolution.Summary(1, 0, 0, 2, 30_000_000L, 1, 30_000_000L);
        CoilResolution.Summary b = new CoilResolution.Summary(2, 0, 1, 6, 60_000_000L, 3, 60_000_000L);
        assertEquals("coils: 3 coiled, 1 unresolved (8 fits, 11.3 ms CPU a fit, 22.5 ms a coiled frame)", a.plus(b).note());
        assertEquals("", new CoilResolution.Summary(0, 0, 0, 0, 0, 0, 0).note());
    }
}
