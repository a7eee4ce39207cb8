package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.TrackTable;
import org.wormsim.skeleton.CentreLineRecording;

/**
 * {@code analyze} of a plate of two worms and a blob of debris (an image folder drawn here): one
 * centre-line file per worm, one WCON record each, the track table, the summary's counts;
 * {@code --worms 1} is the single-worm path; bad counts are one line and exit 2.
 */
class AnalyzePlateCommandTest {
    /** Two dark worms crawling right, one above the other, and a round blob of debris, on light agar. */
    private static Path plate(Path dir, int frames) throws Exception {
        return plate(dir, frames, Integer.MAX_VALUE);
    }

    /** As {@link #plate(Path, int)}, with a third worm between them from frame {@code thirdFrom} on. */
    private static Path plate(Path dir, int frames, int thirdFrom) throws Exception {
        Path clip = Files.createDirectories(dir.resolve("plate"));
        for (int f = 0; f < frames; f++) {
            BufferedImage img = new BufferedImage(200, 140, BufferedImage.TYPE_BYTE_GRAY);
            Graphics2D g = img.createGraphics();
            g.setColor(new Color(200, 200, 200));
            g.fillRect(0, 0, 200, 140);
            g.setColor(new Color(60, 60, 60));
            g.fillRoundRect(20 + 2 * f, 30, 60, 6, 6, 6);
            g.fillRoundRect(30 + 2 * f, 95, 55, 6, 6, 6);
            g.fillOval(150, 60, 14, 14);
            if (f >= thirdFrom) {
                g.fillRoundRect(40 + 2 * f, 64, 50, 6, 6, 6);
            }
            g.dispose();
            ImageIO.write(img, "png", clip.resolve(String.format("%03d.png", f)).toFile());
        }
        return clip;
    }

    private static List<String> listing(Path dir) throws Exception {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void everyWormGetsItsFileItsRecordAndARowAndDebrisNone(@TempDir Path dir) throws Exception {
        Path clip = plate(dir, 12);
        Path out = dir.resolve("out");
        AnalyzeCommandTest.Run r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("2 worms in 2 tracks (0 split after touching, 0 touching episodes)"), r.out());
        assertEquals(List.of("plate.body.txt", "plate.tracks.csv", "plate.wcon", "plate.worm2.body.txt"), listing(out));
        List<TrackTable.Row> rows = TrackTable.read(out.resolve("plate.tracks.csv"));
        assertEquals(2, rows.size(), "the blob of debris starts no track");
        assertEquals(List.of("plate.body.txt", "plate.worm2.body.txt"), rows.stream().map(TrackTable.Row::file).toList());
        CentreLineRecording one = CentreLineFile.read(out.resolve("plate.body.txt"));
        CentreLineRecording two = CentreLineFile.read(out.resolve("plate.worm2.body.txt"));
        assertEquals(12, one.frames().size());
        assertTrue(one.frames().stream().allMatch(f -> f.ok() && f.pathPx().y(0) < 40), "worm 1 is the upper worm");
        assertTrue(two.frames().stream().allMatch(f -> f.ok() && f.pathPx().y(0) > 90), "worm 2 the lower");
        assertTrue(one.provenance().get("worm").startsWith("1 (2 kept of 2 tracks"), one.provenance().get("worm"));
        com.fasterxml.jackson.databind.JsonNode data = org.wormsim.base.Json.mapper().readTree(
                out.resolve("plate.wcon").toFile()).path("data");
        assertEquals(2, data.size(), "one WCON record per worm");
        assertEquals("1", data.get(0).path("id").asText());
        assertEquals("2", data.get(1).path("id").asText());
        assertEquals(12, data.get(1).path("t").size());
        AnalyzeCommandTest.Run again = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--out",
                out.toString());
        assertTrue(again.out().contains("up to date, skipped"), again.out());
    }

    @Test
    void oneWormIsTheLargestRegionOfEachFrameAndFewerFilesRemain(@TempDir Path dir) throws Exception {
        Path clip = plate(dir, 12);
        Path out = dir.resolve("out");
        assertEquals(0, AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--out", out.toString()).exit());
        AnalyzeCommandTest.Run r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--worms", "1",
                "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertFalse(r.out().contains("worms in"), r.out());
        CentreLineRecording one = CentreLineFile.read(out.resolve("plate.body.txt"));
        assertTrue(one.frames().stream().allMatch(f -> f.ok() && f.pathPx().y(0) < 40), "the larger, upper worm");
        assertFalse(one.provenance().containsKey("worm"));
    }

    @Test
    void theLongestNTracksAreKeptAndStaleWormFilesGo(@TempDir Path dir) throws Exception {
        Path clip = plate(dir, 12, 6);
        Path out = dir.resolve("out");
        AnalyzeCommandTest.Run r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--out", out.toString());
        assertTrue(r.out().contains("3 worms in 3 tracks"), r.out());
        assertTrue(Files.exists(out.resolve("plate.worm3.body.txt")));
        r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--worms", "2", "--out", out.toString());
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("2 worms in 3 tracks") && r.out().contains("1 left out"), r.out());
        assertEquals(List.of("plate.body.txt", "plate.tracks.csv", "plate.wcon", "plate.worm2.body.txt"), listing(out),
                "the third worm, seen half as long, is left out and its file of the run before is gone");
        List<TrackTable.Row> rows = TrackTable.read(out.resolve("plate.tracks.csv"));
        assertEquals(List.of(true, true, false), rows.stream().map(TrackTable.Row::kept).toList());
        assertEquals(6, rows.get(2).firstFrame());
        r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", "--min-track-s", "5", "--out", out.toString());
        assertTrue(r.out().contains("0 worms in 3 tracks") && r.out().contains("3 left out (shorter than 5.0 s)"), r.out());
        assertEquals(List.of("plate.body.txt", "plate.tracks.csv", "plate.wcon"), listing(out),
                "the clip's own file says no worm was found");
        assertTrue(CentreLineFile.read(out.resolve("plate.body.txt")).frames().stream().noneMatch(f -> f.hasLine()));
    }

    @Test
    void badWormCountsAndTrackLengthsAreOneLineAndExitTwo(@TempDir Path dir) throws Exception {
        Path clip = plate(dir, 2);
        for (String[] bad : new String[][] {{"--worms", "0"}, {"--worms", "some"}, {"--min-track-s", "-1"}}) {
            Path out = dir.resolve("out-" + bad[1]);
            AnalyzeCommandTest.Run r = AnalyzeCommandTest.run("analyze", clip.toString(), "--fps", "4", bad[0], bad[1],
                    "--out", out.toString());
            assertEquals(2, r.exit(), r.err());
            assertEquals(1, r.err().strip().lines().count(), r.err());
            assertTrue(r.err().contains(bad[0]), r.err());
            assertFalse(Files.exists(out) && listing(out).stream().anyMatch(n -> n.startsWith("plate")), "no outputs");
        }
    }
}
