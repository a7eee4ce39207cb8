package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;

class WconReaderTest {
    @TempDir
    Path dir;

    private Path file(String json) throws Exception {
        Path f = dir.resolve("w.wcon");
        Files.writeString(f, json);
        return f;
    }

    @Test
    void readsAnotherTrackersFileInMillimetresWithHeadAtTheEndAndAGap() throws Exception {
        Path f = file("{\"units\":{\"t\":\"s\",\"x\":\"mm\",\"y\":\"mm\"},\"metadata\":{\"fps\":10},"
                + "\"data\":[{\"id\":\"w1\",\"t\":[0,0.1,0.4],\"head\":\"R\","
                + "\"x\":[[0,0.5,1],[0,0.5,1],[0,0.5,1]],\"y\":[[0,0,0],[1,1,1],[2,2,2]]}]}");

        SkeletonSeries s = WconReader.read(f);

        assertEquals(LengthUnit.UM, s.unit());
        assertEquals(3, s.points());
        assertEquals(5, s.frames().size(), "t = 0, 0.1, (0.2, 0.3 missing), 0.4");
        assertEquals(FrameStatus.NO_WORM, s.frames().get(2).status());
        assertEquals(1000, s.frames().get(0).spine().x(0), 1e-9, "head R: last point first");
        assertEquals(2000, s.frames().get(4).spine().y(0), 1e-9);
    }

    @Test
    void pixelUnitsStayPixelsAndASingleTimeRecordIsAccepted() throws Exception {
        Path f = file("{\"units\":{\"t\":\"s\",\"x\":\"pixels\",\"y\":\"pixels\"},"
                + "\"data\":{\"id\":\"1\",\"t\":0.5,\"x\":[1,2],\"y\":[3,4]}}");

        SkeletonSeries s = WconReader.read(f);

        assertEquals(LengthUnit.PX, s.unit());
        assertEquals(1, s.frames().size());
    }

    @Test
    void headlessOrMultiWormFilesAreRefusedWithAReason() throws Exception {
        Path unknown = file("{\"units\":{\"x\":\"um\",\"y\":\"um\"},\"data\":[{\"id\":\"1\",\"head\":\"?\",\"t\":[0],"
                + "\"x\":[[1,2]],\"y\":[[3,4]]}]}");
        InputException e = assertThrows(InputException.class, () -> WconReader.read(unknown));
        assertTrue(e.getMessage().contains("skeletonize"), e.getMessage());

        Path two = file("{\"units\":{\"x\":\"um\",\"y\":\"um\"},\"data\":[{\"id\":\"1\",\"t\":[0],\"x\":[[1,2]],"
                + "\"y\":[[3,4]]},{\"id\":\"2\",\"t\":[0],\"x\":[[1,2]],\"y\":[[3,4]]}]}");
        InputException e2 = assertThrows(InputException.class, () -> WconReader.read(two));
        assertTrue(e2.getMessage().contains("more than one worm"), e2.getMessage());
    }
}
