package org.wormsim.wcon;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvFileSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The reader on test files written from the WCON rules (src/test/resources/wcon, one per rule;
 * broken/expected.csv gives, for each file that breaks a rule, where and what the message names).
 * Expected coordinates are worked out by hand from each file's units and offsets.
 */
class WconReaderTest {
    static final Path FILES = Path.of("src", "test", "resources", "wcon");

    @TempDir
    Path dir;

    private static WconReader.Contents read(String name) {
        return WconReader.readAll(FILES.resolve(name));
    }

    /** A file in µm and s with one record of {@code id} "1" whose other fields are {@code record}. */
    private Path micrometres(String name, String record) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, "{\"units\":{\"t\":\"s\",\"x\":\"um\",\"y\":\"um\"},\"data\":[{\"id\":\"1\"," + record + "}]}");
        return f;
    }

    private static SkeletonFrame frame(SkeletonSeries s, int i) {
        return s.frames().get(i);
    }

    @Test
    void everyIdOfAMultiWormFileIsItsOwnWormWithNumericIdsAsText() {
        WconReader.Contents c = read("multi-worm.wcon");

        assertEquals(List.of("1", "w2", "3"), c.worms().stream().map(WconReader.Worm::id).toList());
        SkeletonSeries w1 = c.worms().get(0).series();
        assertEquals(3, w1.frames().size());
        assertEquals(30, frame(w1, 2).spine().x(2), 0);
        assertEquals(52, frame(c.worms().get(1).series(), 1).spine().y(0), 0);
        assertEquals(-25, frame(c.worms().get(2).series(), 0).spine().x(2), 0, "a record of a single time");
        assertEquals("w2", c.worms().get(1).series().provenance().get("wcon_id"));
        InputException one = assertThrows(InputException.class, () -> WconReader.read(FILES.resolve("multi-worm.wcon")));
        assertTrue(one.getMessage().contains("holds 3 worms (ids 1, w2, 3)"), one.getMessage());
    }

    @Test
    void unitsWithPrefixesAndFullNamesConvertToSecondsAndMicrometres() {
        SkeletonSeries s = read("units.wcon").worms().get(0).series();

        assertEquals(LengthUnit.UM, s.unit());
        assertEquals(0.04, frame(s, 1).timeS(), 1e-15, "40 ms");
        assertEquals(25, s.fps(), 1e-9, "1 / median step");
        assertEquals(0.1 * 1e4 + 0.11 * 1e3, frame(s, 1).spine().x(1), 1e-9, "x in mm plus ox 0.1 cm");
        assertEquals(5, frame(s, 1).spine().y(0), 1e-12, "y in micrometres");
    }

    /** Times as frame indices at 25 frames/s, x in half micrometres, y in points (1/72 inch). */
    @Test
    void unitsWithScalarFactorsScaleTheirValues() {
        SkeletonSeries s = read("scalar-units.wcon").worms().get(0).series();

        assertEquals(0.08, frame(s, 2).timeS(), 1e-15, "frame 2 at 0.04 s per unit");
        assertEquals(25, s.fps(), 1e-9);
        assertEquals(6, frame(s, 1).spine().x(1), 1e-12, "12 half-micrometres");
        assertEquals(25400, frame(s, 1).spine().y(0), 1e-9, "72 points, one inch");
    }

    @Test
    void offsetsAddToEveryPointOnceOrPerTime() {
        SkeletonSeries s = read("offsets.wcon").worms().get(0).series();

        assertEquals(1010, frame(s, 0).spine().x(1), 0);
        assertEquals(2000, frame(s, 0).spine().y(0), 0);
        assertEquals(1001, frame(s, 1).spine().x(0), 0);
        assertEquals(3000, frame(s, 1).spine().y(1), 0);
    }

    @Test
    void singlePositionsAndCentroidsMakeCentroidOnlyWormsWithOffsetCentroids() {
        WconReader.Contents c = read("centroids.wcon");
        SkeletonSeries a = c.worms().get(0).series();
        SkeletonSeries b = c.worms().get(1).series();

        assertTrue(a.centroidOnly());
        assertEquals("centroid", a.segmentation());
        assertEquals(4, a.frames().size());
        assertEquals(1300, frame(a, 3).spine().x(0), 1e-9);
        assertEquals(4050, frame(b, 1).spine().x(0), 1e-9, "cx 3.05 mm plus ox 1 mm");
        assertEquals(4000, frame(b, 1).spine().y(0), 1e-9);
    }

    @Test
    void chunksAreFollowedBothWaysFromAnyOneOfThemAndEachKeepsItsUnits() {
        for (String start : List.of("chunks_0.wcon", "chunks_1.wcon", "chunks_2.wcon")) {
            WconReader.Contents c = read(start);
            SkeletonSeries s = c.worms().get(0).series();

            assertEquals(3, c.files().size(), start);
            assertEquals(List.of(0.0, 1.0, 2.0, 3.0, 4.0), s.frames().stream().map(SkeletonFrame::timeS).toList(), start);
            assertEquals(5, frame(s, 4).spine().x(1), 1e-9, "0.005 mm");
        }
    }

    @Test
    void aZippedFileReadsLikeThePlainOne() throws Exception {
        Path zip = dir.resolve("zipped.wcon.zip");
        try (OutputStream out = Files.newOutputStream(zip); ZipOutputStream z = new ZipOutputStream(out)) {
            z.putNextEntry(new ZipEntry("zipped.wcon"));
            z.write(Files.readAllBytes(FILES.resolve("zipped.wcon")));
            z.closeEntry();
        }

        SkeletonSeries zipped = WconReader.read(zip);
        SkeletonSeries plain = WconReader.read(FILES.resolve("zipped.wcon"));

        assertEquals(plain.frames(), zipped.frames());
        Path notZip = dir.resolve("bad.wcon.zip");
        Files.writeString(notZip, "{}");
        InputException e = assertThrows(InputException.class, () -> WconReader.read(notZip));
        assertTrue(e.getMessage().startsWith(notZip + ": not a zip archive"), e.getMessage());
    }

    @Test
    void metadataAndCustomFieldsAreKeptForTheOutputs() {
        SkeletonSeries s = read("metadata.wcon").worms().get(0).series();

        assertEquals("Tierpsy Tracker 1.5.1", s.provenance().get("source_software"));
        var meta = WconReader.parse(s.provenance().get("wcon_metadata"));
        assertEquals("CB4856", meta.get("strain").asText());
        assertEquals("f1c3a7e2-5b0d-4e8a-9c61-2d7b8e4f0a93", meta.get("id").asText(), "the experiment's id");
        assertEquals("Behavioural Genomics", meta.get("lab").get("name").asText());
        assertEquals("2012-04-23T18:25:43.511Z", meta.get("timestamp").asText());
        assertEquals("plate 7", meta.get("@lab-notes").asText());
        assertEquals(2, WconReader.parse(s.provenance().get("wcon_custom")).get("@OMG").get("version").asInt());
        assertEquals(1.6, WconReader.parse(s.provenance().get("wcon_record_custom")).get(0).get("@OMG").get("speed").get(1)
                .asDouble(), 0);
    }

    @Test
    void recordsOfOneIdMergeInTimeOrderAndAgreeingRepeatsCountOnce() {
        SkeletonSeries s = read("merged-records.wcon").worms().get(0).series();

        assertEquals(List.of(0.0, 0.1, 0.2, 0.3, 0.4), s.frames().stream().map(SkeletonFrame::timeS).toList());
        assertEquals(4, frame(s, 4).spine().x(0), 0, "head R: the last point comes first");
        assertEquals(3, frame(s, 3).spine().x(0), 0);
    }

    @Test
    void frameRateAndGapsCarryOverAndHeadlessSkeletonsAreRefused() throws Exception {
        Path f = dir.resolve("gap.wcon");
        Files.writeString(f, "{\"units\":{\"t\":\"s\",\"x\":\"mm\",\"y\":\"mm\"},\"data\":[{\"id\":\"w1\",\"t\":[0,0.1,0.2,0.5],"
                + "\"x\":[[0,0.5,1],[0,0.5,1],[0,0.5,1],[0,0.5,1]],\"y\":[[0,0,0],[1,1,1],[2,2,2],[3,3,3]]}]}");
        SkeletonSeries s = WconReader.read(f);
        assertEquals(10, s.fps(), 1e-9, "1 / the median time step");
        assertEquals(6, s.frames().size(), "t = 0, 0.1, 0.2, (0.3, 0.4 missing), 0.5");
        assertEquals(FrameStatus.NO_WORM, frame(s, 3).status());
        assertEquals(FrameStatus.OK, frame(s, 5).status());

        Path headless = micrometres("headless.wcon", "\"head\":\"?\",\"t\":[0],\"x\":[[1,2]],\"y\":[[3,4]]");
        InputException e = assertThrows(InputException.class, () -> WconReader.read(headless));
        assertTrue(e.getMessage().contains("skeletonize"), e.getMessage());
    }

    @Test
    void timesWithOnlyAPositionInASkeletonWormAreCentroidOnlyFrames() throws Exception {
        Path f = micrometres("mixed.wcon", "\"t\":[0,1,2],\"x\":[[0,1],5,null],\"y\":[[0,0],5,null]");

        SkeletonSeries s = WconReader.read(f);

        assertEquals(2, s.points());
        assertEquals(List.of(FrameStatus.OK, FrameStatus.CENTROID_ONLY, FrameStatus.NO_WORM),
                s.frames().stream().map(SkeletonFrame::status).toList());
        assertNull(frame(s, 1).spine());
    }

    /**
     * WCON: "any software that reads WCON should ignore any unrecognised key-value pair". A field
     * neither WCON's nor custom, at the top level, in a record or in the metadata, is skipped and
     * the data read as without it.
     */
    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"unrecognised-top-level-field.wcon", "unrecognised-record-field.wcon",
        "unrecognised-metadata-field.wcon"})
    void unrecognisedFieldsAreIgnored(String file) {
        SkeletonSeries s = WconReader.read(FILES.resolve(file));

        assertTrue(s.frames().size() >= 1, file);
        assertEquals(2, s.points(), file);
        assertEquals(0.0, s.frames().get(0).spine().x(0), 1e-12);
        assertEquals(1.0, s.frames().get(0).spine().x(1), 1e-12);
    }

    @ParameterizedTest(name = "{0}")
    @CsvFileSource(resources = "/wcon/broken/expected.csv", numLinesToSkip = 1)
    void aFileBreakingARuleIsOneLineNamingFileRecordAndRule(String file, String where, String what) {
        Path f = FILES.resolve("broken").resolve(file);

        InputException e = assertThrows(InputException.class, () -> WconReader.readAll(f));

        String m = e.getMessage();
        assertTrue(m.startsWith(f + ": " + where), m);
        assertTrue(m.contains(what), m);
        assertTrue(file.equals("not-json.wcon") || m.contains("(WCON rule: "), m);
        assertFalse(m.contains("\n"), m);
    }

    @ParameterizedTest
    @ValueSource(strings = {"{\"current\": \"c\", \"next\": \"\\u0000\"}", "{\"current\": \"c\", \"next\": \"x/\\u0000\"}"})
    void aChunkNameThatIsNoFileNameIsRefusedNamingTheFile(String files) throws Exception {
        Path f = dir.resolve("c.wcon");
        Files.writeString(f, "{\"units\": {\"t\": \"s\", \"x\": \"um\", \"y\": \"um\"}, \"files\": " + files
                + ", \"data\": {\"id\": 1, \"t\": 0, \"x\": [1, 2], \"y\": [1, 2]}}");
        InputException e = assertThrows(InputException.class, () -> WconReader.readAll(f));
        assertTrue(e.getMessage().startsWith(f + ": files.next[0]: "), e.getMessage());
    }

    @Test
    void aCoordinateBeyondTheDoubleRangeIsRefusedNamingTheRecordAndTime() throws Exception {
        Path f = dir.resolve("huge.wcon");
        Files.writeString(f, "{\"units\": {\"t\": \"s\", \"x\": \"m\", \"y\": \"m\"},"
                + " \"data\": {\"id\": 1, \"t\": [0, 1], \"x\": [[1, 2], [1, 1e307]], \"y\": [[1, 2], [1, 2]]}}");
        InputException e = assertThrows(InputException.class, () -> WconReader.readAll(f));
        assertTrue(e.getMessage().startsWith(f + ": data (id '1'): t[1]: "), e.getMessage());
    }
}
