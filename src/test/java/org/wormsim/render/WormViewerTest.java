package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/**
 * The window under Xvfb. A window needs a DISPLAY, which a running JVM cannot acquire, so the
 * viewer runs in a child JVM ({@link ViewerProbe}) on a private Xvfb server started here.
 */
class WormViewerTest {
    @Test
    void windowRunsTwoSimulatedSecondsRespondsToPauseAndStepAndSavesAScreenshot() throws Exception {
        Path xvfb = Stream.find("Xvfb");
        if (xvfb == null) {
            GlAssumptions.unavailable("Xvfb not installed (apt-get install " + GlBackend.XVFB_PACKAGES + ")");
        }
        Path out = Path.of("target", "render-test").toAbsolutePath();
        Files.createDirectories(out);
        Path png = out.resolve("viewer.png");
        Files.deleteIfExists(png);
        // -displayfd: Xvfb picks a free display itself and prints its number (no race with other tests)
        Process server = new ProcessBuilder(xvfb.toString(), "-displayfd", "1", "-screen", "0", "1024x768x24",
                "-nolisten", "tcp").redirectError(out.resolve("xvfb.log").toFile()).start();
        try {
            String display = new java.io.BufferedReader(new java.io.InputStreamReader(server.getInputStream(),
                    StandardCharsets.US_ASCII)).readLine();
            assertTrue(display != null && display.matches("\\d+"), "Xvfb chose a display: " + display);
            String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
            Path log = out.resolve("viewer-probe.log");
            ProcessBuilder pb = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-cp", cp, ViewerProbe.class.getName(), png.toString())
                    .redirectErrorStream(true).redirectOutput(log.toFile());
            pb.environment().put("DISPLAY", ":" + display);
            Process child = pb.start();
            boolean finished = child.waitFor(90, TimeUnit.SECONDS);
            if (!finished) {
                child.destroyForcibly();
            }
            String text = Files.readString(log, StandardCharsets.UTF_8);
            assertTrue(finished, "viewer probe timed out:\n" + text);
            assertEquals(0, child.exitValue(), "viewer probe failed:\n" + text);
            BufferedImage img = ImageIO.read(png.toFile());
            assertEquals(800, img.getWidth());
            assertTrue(distinctColours(img) > 50, "screenshot shows a scene");
        } finally {
            server.destroy();
            server.waitFor(5, TimeUnit.SECONDS);
        }
    }

    private static int distinctColours(BufferedImage img) {
        java.util.Set<Integer> c = new java.util.HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 4) {
            for (int x = 0; x < img.getWidth(); x += 4) {
                c.add(img.getRGB(x, y));
            }
        }
        return c.size();
    }

    /** Finds executables on PATH. */
    private static final class Stream {
        static Path find(String name) throws IOException {
            for (String dir : List.of(System.getenv().getOrDefault("PATH", "/usr/bin").split(":"))) {
                Path p = Path.of(dir, name);
                if (Files.isExecutable(p)) {
                    return p;
                }
            }
            return null;
        }
    }
}
