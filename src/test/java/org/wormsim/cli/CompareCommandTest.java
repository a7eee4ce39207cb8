package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

class CompareCommandTest {
    @TempDir
    Path dir;

    /** A 30 s "simulation" (Table 1 points, µm) and a 10 s "video" in pixels (uniform 25, 3 µm/px). */
    private void inputs() throws Exception {
        SkeletonSeries sim = new SyntheticWorm(1000, 22, 0.65, 0.3).series(25, 750, SyntheticWorm.table1());
        SkeletonFile.write(dir.resolve("run/worm.skeleton.csv"), sim);
        SyntheticWorm real = new SyntheticWorm(1100, 19, 0.6, 0.36);
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i < 320; i++) {
            Spine s = real.at(i / 32.0, SyntheticWorm.uniform(25)).scaled(1 / 3.0);
            frames.add(i % 50 == 7 ? new SkeletonFrame(i, i / 32.0, org.wormsim.skeleton.FrameStatus.LOOP, null)
                    : SkeletonFrame.ok(i, i / 32.0, s));
        }
        SkeletonFile.write(dir.resolve("clip.skeleton.csv"),
                new SkeletonSeries(LengthUnit.PX, 26, 32, "uniform", Map.of(), frames));
    }

    /** Distinct colours in the image: a chart with data has many more than an empty frame. */
    private static int colours(BufferedImage img) {
        Set<Integer> c = new HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 2) {
            for (int x = 0; x < img.getWidth(); x += 2) {
                c.add(img.getRGB(x, y));
            }
        }
        return c.size();
    }

    private static boolean hasColourNear(BufferedImage img, int rgb) {
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y);
                int d = Math.abs(((p >> 16) & 255) - ((rgb >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((rgb >> 8) & 255))
                        + Math.abs((p & 255) - (rgb & 255));
                if (d < 30) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void writesAnHtmlReportWhosePlotsOpenAndShowBothSides() throws Exception {
        inputs();
        Path report = dir.resolve("report");

        CliRun r = CliRun.of("compare", "--sim", dir.resolve("run").toString(), "--video",
                dir.resolve("clip.skeleton.csv").toString(), "--out", report.toString());

        assertEquals(0, r.exit(), r.err());
        String html = Files.readString(report.resolve("index.html"));
        for (String png : List.of("fig5_velocity_amplitude.png", "fig5_summary_bars.png", "fig6_bend_per_joint.png",
                "kymogram_sim_worm.png", "kymogram_video_clip.png")) {
            assertTrue(html.contains(png), png + " linked");
            BufferedImage img = ImageIO.read(report.resolve(png).toFile());
            assertEquals(900, img.getWidth(), png);
            assertTrue(colours(img) > 40, png + " shows data: " + colours(img) + " colours");
        }
        for (String png : List.of("fig5_velocity_amplitude.png", "fig6_bend_per_joint.png")) {
            BufferedImage img = ImageIO.read(report.resolve(png).toFile());
            assertTrue(hasColourNear(img, 0x1f77b4) && hasColourNear(img, 0xd62728), png + " draws both sides");
        }
        assertTrue(html.contains("frequency_hz") && html.contains("amplitude_pct"), "feature table");
        assertTrue(html.contains("0.36 ± 0.08"), "literature column");
        List<String> csv = Files.readAllLines(report.resolve("comparison.csv"));
        String freq = csv.stream().filter(l -> l.startsWith("frequency_hz,")).findFirst().orElseThrow();
        String[] c = freq.split(",");
        assertEquals(0.3, Double.parseDouble(c[1]), 0.01);
        assertEquals(0.36, Double.parseDouble(c[2]), 0.011);
        assertEquals(Double.parseDouble(c[1]) - Double.parseDouble(c[2]), Double.parseDouble(c[3]), 1e-5);
    }

    @Test
    void missingVideoIsAUsageError() {
        CliRun r = CliRun.of("compare", "--sim", dir.toString(), "--out", dir.resolve("r").toString());

        assertEquals(2, r.exit());
        assertTrue(r.err().contains("--video"), r.err());
    }
}
