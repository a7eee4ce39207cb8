package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.ExitCode;
import org.wormsim.base.Json;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.WconTestFiles;

/** {@code features} and {@code compare} on WCON as other trackers write it (issue 12's acceptance). */
class WconFeaturesCommandTest {
    private static final Path FILES = Path.of("src", "test", "resources", "wcon");

    @TempDir
    Path dir;

    private static List<String> rows(Path clipsCsv) throws Exception {
        return Files.readAllLines(clipsCsv).stream().skip(1).map(l -> l.substring(l.indexOf(','))).toList();
    }

    @Test
    void aThreeWormFileGivesThreeClipsEqualToThreeSingleWormFiles() throws Exception {
        List<SkeletonSeries> worms = WconTestFiles.threeWorms(61);
        Path plate = WconTestFiles.write(dir.resolve("plate.wcon"), worms);
        List<String> singles = new java.util.ArrayList<>();
        for (int w = 0; w < 3; w++) {
            singles.add(WconTestFiles.write(dir.resolve("single").resolve("w" + (w + 1) + ".wcon"), List.of(worms.get(w))).toString());
        }

        CliRun multi = CliRun.of("features", plate.toString(), "--out", dir.resolve("m").toString());
        List<String> args = new java.util.ArrayList<>(List.of("features"));
        args.addAll(singles);
        args.addAll(List.of("--out", dir.resolve("s").toString()));
        CliRun single = CliRun.of(args.toArray(String[]::new));

        assertEquals(0, multi.exit(), multi.err());
        assertEquals(0, single.exit(), single.err());
        List<String> clips = Files.readAllLines(dir.resolve("m/clips.csv"));
        assertEquals(List.of("plate-1", "plate-2", "plate-3"), clips.stream().skip(1).map(l -> l.split(",")[0]).toList());
        assertEquals(rows(dir.resolve("s/clips.csv")), rows(dir.resolve("m/clips.csv")), "every feature column equal");
        JsonNode json = Json.mapper().readTree(dir.resolve("m/features.json").toFile());
        assertEquals("2", json.at("/clips/1/wcon/id").asText());

        CliRun picked = CliRun.of("features", plate.toString(), "--id", "3,1", "--out", dir.resolve("p").toString());
        assertEquals(0, picked.exit(), picked.err());
        assertEquals(3, Files.readAllLines(dir.resolve("p/clips.csv")).size(), "header and worms 1 and 3");
        assertTrue(Files.exists(dir.resolve("p/plate-3.frames.csv")));
    }

    @Test
    void aFileBreakingARuleIsOneLineAndTheBatchGoesOn() throws Exception {
        Path bad = FILES.resolve("broken/record-fewer-x-than-t.wcon");
        Path good = FILES.resolve("multi-worm.wcon");

        CliRun both = CliRun.of("features", bad.toString(), good.toString(), "--out", dir.resolve("b").toString());
        CliRun alone = CliRun.of("features", bad.toString(), "--out", dir.resolve("a").toString());

        assertEquals(ExitCode.PARTIAL.code(), both.exit(), both.err());
        assertEquals(1, both.errLines(), both.err());
        assertTrue(both.err().contains(bad + ": data[0] (id '1'): x and y must be arrays of 3 entries"), both.err());
        assertTrue(both.err().contains("(WCON rule: x and y give one entry per time in t)"), both.err());
        assertTrue(Files.exists(dir.resolve("b/multi-worm-w2.summary.csv")));
        assertEquals(ExitCode.USAGE.code(), alone.exit());
        assertEquals(1, alone.errLines(), alone.err());
        assertFalse(alone.err().contains("Exception"), alone.err());
    }

    @Test
    void centroidOnlyWormsGiveSpeedPathAndPausesAndSayWhatIsNotComputable() throws Exception {
        CliRun r = CliRun.of("features", FILES.resolve("centroids.wcon").toString(), "--out", dir.toString());

        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("centroids-a: 4/4 frames, centroid only: speed 200.0 um/s, path 300.0 um"), r.out());
        assertTrue(r.out().contains("not computable: forward_velocity_um_per_s, amplitude_pct"), r.out());
        JsonNode clip = Json.mapper().readTree(dir.resolve("features.json").toFile()).at("/clips/0");
        assertEquals("centroid-only data: no centre line", clip.at("/not_computable/frequency_hz").asText());
        assertEquals("frame,t_s,status,motion,cx_um", Files.readAllLines(dir.resolve("centroids-a.frames.csv")).get(0)
                .substring(0, 29));
    }

    /** Centroid-only worms cannot be forward (no head): with --motion forward each is one line, its frames still written. */
    @Test
    void centroidOnlyWormsHaveNoForwardStretchAndEachSaysSo() throws Exception {
        Path f = FILES.resolve("centroids.wcon");

        CliRun r = CliRun.of("features", f.toString(), "--motion", "forward", "--out", dir.toString());

        assertEquals(ExitCode.USAGE.code(), r.exit(), "no clip could be measured");
        assertEquals(2, r.errLines(), r.err());
        assertTrue(r.err().contains("centroids-a (" + f + "): no forward stretch of at least 3.0 s (--motion forward)"),
                r.err());
        assertTrue(Files.readAllLines(dir.resolve("centroids-b.frames.csv")).get(1).contains(",unknown,"));
        assertFalse(Files.exists(dir.resolve("centroids-a.summary.csv")));
    }

    @Test
    void metadataAndCustomFieldsReachFeaturesJsonAndChunksInAFolderAreOneClip() throws Exception {
        Path folder = dir.resolve("chunks");
        Files.createDirectories(folder);
        for (String c : List.of("chunks_0.wcon", "chunks_1.wcon", "chunks_2.wcon")) {
            Files.copy(FILES.resolve(c), folder.resolve(c));
        }

        CliRun meta = CliRun.of("features", FILES.resolve("metadata.wcon").toString(), "--out", dir.resolve("m").toString());
        CliRun chunks = CliRun.of("features", folder.toString(), "--out", dir.resolve("c").toString());

        assertEquals(0, meta.exit(), meta.err());
        JsonNode w = Json.mapper().readTree(dir.resolve("m/features.json").toFile()).at("/clips/0/wcon");
        assertEquals("CB4856", w.at("/metadata/strain").asText());
        assertEquals("Tierpsy Tracker 1.5.1", w.at("/software").asText());
        assertEquals(2, w.at("/custom/@OMG/version").asInt());
        assertEquals(0, chunks.exit(), chunks.err());
        assertEquals(2, Files.readAllLines(dir.resolve("c/clips.csv")).size(), "header and one clip of five frames");
        assertTrue(chunks.out().contains("chunks_0: 5/5 frames"), chunks.out());
    }

    @Test
    void compareTakesEveryWormOfAWconFileAsAVideoClip() throws Exception {
        List<SkeletonSeries> worms = WconTestFiles.threeWorms(41);
        Path plate = WconTestFiles.write(dir.resolve("plate.wcon"), worms);
        Path sim = WconTestFiles.write(dir.resolve("sim.wcon"), List.of(worms.get(0)));

        CliRun r = CliRun.of("compare", "--sim", sim.toString(), "--video", plate.toString(),
                FILES.resolve("broken/no-units.wcon").toString(), "--out", dir.resolve("report").toString());

        assertEquals(ExitCode.PARTIAL.code(), r.exit(), r.err());
        assertTrue(r.out().contains("1 simulation and 3 video clips"), r.out());
        assertTrue(r.err().contains("no-units.wcon: units: missing"), r.err());
    }

    @Test
    void simulateWritesZippedWconCarryingTheResolvedConfig() throws Exception {
        Path run = dir.resolve("run");

        CliRun r = CliRun.of("simulate", "--seconds", "1", "--out", run.toString(), "--quiet", "--wcon-zip",
                "--set", "cpg.intervalMs=120");

        assertEquals(0, r.exit(), r.err());
        assertFalse(Files.exists(run.resolve("worm.wcon")));
        SkeletonSeries wcon = org.wormsim.wcon.WconReader.read(run.resolve("worm.wcon.zip"));
        SkeletonSeries csv = org.wormsim.io.SkeletonFile.read(run.resolve("worm.skeleton.csv"));
        assertEquals(csv.frames().size(), wcon.frames().size());
        assertEquals(csv.frames().get(10).spine().x(3), wcon.frames().get(10).spine().x(3), 5e-4, "the CSV's 3 decimals");
        assertEquals(120, Json.mapper().readTree(wcon.provenance().get("settings")).at("/cpg/intervalMs").asDouble(), 0);
    }
}
