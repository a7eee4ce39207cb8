package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.TestEnvironment;

/** A render killed with SIGKILL halfway through its frames, in a child JVM. */
class KilledRenderTest {
    private static List<String> listing(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    private static Optional<Path> staging(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".frames.partial-")).findFirst();
        }
    }

    private static long pngs(Path folder) {
        try (Stream<Path> s = Files.list(folder)) {
            return s.filter(p -> p.toString().endsWith(".png")).count();
        } catch (IOException e) {
            return 0; // the folder went away (the render finished): counted as not seen mid-render
        }
    }

    @Test
    void killedRenderLeavesNoFramesFolderAndTheNextRenderCleansUp(@TempDir Path dir) throws Exception {
        TestEnvironment.require(RenderCommandTest.glAvailable(),
                "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        Path frames = dir.resolve("frames");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "render", "--seconds", "40", "--fps", "20", "--size", "320x240", "--um-per-px", "6",
                "--out", dir.resolve("clip.mkv").toString(), "--frames-dir", frames.toString())
                .redirectErrorStream(true).redirectOutput(dir.resolve("child.log").toFile()).start();
        long seen = 0;
        try {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
            while (seen < 20 && p.isAlive() && System.nanoTime() < deadline) {
                seen = Math.max(pngs(frames), staging(dir).map(KilledRenderTest::pngs).orElse(0L));
                Thread.sleep(20);
            }
        } finally {
            p.destroyForcibly();
            p.waitFor(30, TimeUnit.SECONDS);
        }
        assertTrue(seen >= 20, "the render was killed after writing " + seen + " frames: "
                + Files.readString(dir.resolve("child.log")));
        assertFalse(Files.exists(frames), "a killed render left " + frames + ": " + listing(dir));
        assertFalse(Files.exists(dir.resolve("clip.mkv")), "a killed render left a clip: " + listing(dir));
        Path left = staging(dir).orElseThrow();
        CliRun a = CliRun.of("analyze", left.toString(), "--fps", "20", "--out", dir.resolve("o").toString());
        assertEquals(2, a.exit(), a.err());
        assertTrue(a.err().contains("an unfinished output folder"), a.err());

        CliRun r = CliRun.of("render", "--seconds", "0.4", "--fps", "5", "--size", "96x64", "--um-per-px", "16",
                "--out", dir.resolve("clip.mkv").toString(), "--frames-dir", frames.toString());
        assertEquals(0, r.exit(), r.err());
        assertEquals(List.of("frame_00000.png", "frame_00001.png", "frame_00002.png", "frames.json"), listing(frames));
        assertTrue(listing(dir).stream().noneMatch(n -> n.startsWith(".frames")), "leftovers: " + listing(dir));
    }
}
