package org.wormsim.headtag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.TestEnvironment;
import org.wormsim.base.Box;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

/**
 * The tagging window, once, on a private Xvfb display: a child JVM runs {@link TaggingWindowDriver},
 * which drives the window with synthetic mouse and key events and saves a screenshot (kept in
 * target/tagging-window.png). Skipped where Xvfb is not installed.
 */
class TaggingWindowTest {
    @TempDir
    Path dir;

    private static Path xvfb() {
        for (String d : System.getenv().getOrDefault("PATH", "/usr/bin").split(":")) {
            Path p = Path.of(d, "Xvfb");
            if (Files.isExecutable(p)) {
                return p;
            }
        }
        return null;
    }

    private void clips() throws Exception {
        for (String n : List.of("a", "b", "c")) {
            double[] xy = new double[2 * 121];
            for (int i = 0; i <= 120; i++) {
                xy[2 * i] = 60 + 2.5 * i;
                xy[2 * i + 1] = 150 + 40 * Math.sin(i / 20.0);
            }
            CentreLineFile.write(dir.resolve(n + CentreLineFile.SUFFIX), new CentreLineRecording(n + ".avi", 480, 320,
                    new Box(0, 0, 480, 320), 5, Double.NaN, Map.of(), List.of(
                            new CentreLineFrame(0, 0, FrameStatus.OK, Spine.of(xy))), null));
        }
    }

    @Test
    void windowTagsSkipsAndUndoesUnderSyntheticEventsAndIsScreenshot() throws Exception {
        Path xvfb = xvfb();
        TestEnvironment.require(xvfb != null, "Xvfb not installed (apt-get install xvfb)");
        clips();
        Process server = new ProcessBuilder(xvfb.toString(), "-displayfd", "1", "-screen", "0", "1280x1024x24",
                "-nolisten", "tcp").redirectError(dir.resolve("xvfb.log").toFile()).start();
        Path shot = Path.of("target", "tagging-window.png").toAbsolutePath();
        try {
            String display;
            try (var out = new java.io.BufferedReader(new java.io.InputStreamReader(server.getInputStream()))) {
                display = out.readLine();
            }
            assertTrue(display != null && display.matches("\\d+"), "Xvfb chose a free display: " + display);
            List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-Djava.awt.headless=false", "-cp", System.getProperty("java.class.path"),
                    TaggingWindowDriver.class.getName(), dir.toString(), shot.toString()));
            ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true)
                    .redirectOutput(dir.resolve("driver.log").toFile());
            pb.environment().put("DISPLAY", ":" + display);
            Process driver = pb.start();
            boolean done = driver.waitFor(90, TimeUnit.SECONDS);
            if (!done) {
                driver.destroyForcibly();
            }
            String log = Files.readString(dir.resolve("driver.log"));
            assertTrue(done, "driver finished: " + log);
            assertEquals(0, driver.exitValue(), log);
        } finally {
            server.destroy();
            server.waitFor(5, TimeUnit.SECONDS);
        }

        HeadTag a = CentreLineFile.read(dir.resolve("a" + CentreLineFile.SUFFIX)).headTag();
        assertEquals(HeadTag.Source.MANUAL, a.source());
        assertEquals(60 + 2.5 * 120, a.xPx(), 1e-9, "the click on end 2 tagged it");
        assertNull(CentreLineFile.read(dir.resolve("b" + CentreLineFile.SUFFIX)).headTag(), "b was skipped");
        assertNull(CentreLineFile.read(dir.resolve("c" + CentreLineFile.SUFFIX)).headTag(), "c's tag was undone");
        assertTrue(Files.readString(dir.resolve(TaggingSession.STATE_FILE)).contains("b.body.txt"));
        BufferedImage img = ImageIO.read(shot.toFile());
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 3) {
            for (int x = 0; x < img.getWidth(); x += 3) {
                colours.add(img.getRGB(x, y));
            }
        }
        assertTrue(img.getWidth() > 400 && colours.size() > 20, "screenshot shows the window");
    }
}
