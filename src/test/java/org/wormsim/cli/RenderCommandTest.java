package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RenderCommandTest {
    @Test
    void badSizeIsAUsageError(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1", "--size", "10x10", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("size must be WxH"), r.err());
    }

    @Test
    void nonPositiveFrameRateIsAUsageError(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "1", "--fps", "0", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit());
        assertTrue(r.err().contains("must be > 0"), r.err());
    }

    @Test
    void unsupportedVideoExtensionIsOneLine(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "64x48", "--out", dir.resolve("c.gif").toString());
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("'.gif'"), r.err());
    }

    @Test
    void oddVideoSizeIsRefusedBeforeSimulating(@TempDir Path dir) {
        CliRun r = CliRun.of("render", "--seconds", "0.2", "--size", "65x48", "--out", dir.resolve("c.mp4").toString());
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("even"), r.err());
    }

    @Test
    void benchRenderAndViewAreRegistered() {
        assertEquals(0, CliRun.of("bench", "render", "--help").exit());
        assertEquals(0, CliRun.of("view", "--help").exit());
        assertEquals(2, CliRun.of("bench", "render", "--frames", "0").exit());
    }
}
