package org.wormsim.headtag;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Box;
import org.wormsim.headtag.TaggingSession.ClipState;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

class TaggingSessionTest {
    @TempDir
    Path dir;

    /** Three clips, each a straight 100 px path from (10, 50) to (110, 50) after one empty frame. */
    @BeforeEach
    void clips() throws Exception {
        double[] xy = new double[2 * 101];
        for (int i = 0; i <= 100; i++) {
            xy[2 * i] = 10 + i;
            xy[2 * i + 1] = 50;
        }
        for (String n : List.of("a", "b", "c")) {
            CentreLineFile.write(dir.resolve(n + CentreLineFile.SUFFIX), new CentreLineRecording(n + ".avi", 200, 100,
                    new Box(0, 0, 200, 100), 5, Double.NaN, Map.of(), List.of(
                            new CentreLineFrame(0, 0, FrameStatus.NO_WORM, null),
                            new CentreLineFrame(1, 0.2, FrameStatus.OK, Spine.of(xy))), null));
        }
    }

    private HeadTag tagIn(String name) {
        return CentreLineFile.read(dir.resolve(name + CentreLineFile.SUFFIX)).headTag();
    }

    @Test
    void clickWritesAManualTagAtTheNearestEndAndMovesOn() throws Exception {
        TaggingSession s = TaggingSession.open(dir);

        HeadTag t = s.clickAt(107, 53);

        assertEquals(new HeadTag(1, 110, 50, HeadTag.Source.MANUAL, 1), t);
        assertEquals(t, tagIn("a"));
        assertEquals(1, s.currentIndex());
        assertTrue(s.status().startsWith("1 of 3 clips tagged, 0 skipped — clip 2 of 3: b.body.txt (untagged)"),
                s.status());
        try (var files = Files.list(dir)) {
            assertTrue(files.noneMatch(p -> p.toString().endsWith(".part")), "no temporary files left");
        }
    }

    @Test
    void keyChoiceOfAMarkedEndTagsIt() throws Exception {
        TaggingSession s = TaggingSession.open(dir);

        s.chooseEnd(0);

        assertEquals(10, tagIn("a").xPx());
    }

    @Test
    void clickAwayFromBothEndsIsRefusedAndChangesNothing() throws Exception {
        TaggingSession s = TaggingSession.open(dir);

        assertThrows(IllegalArgumentException.class, () -> s.clickAt(60, 50));

        assertNull(tagIn("a"));
        assertEquals(0, s.currentIndex());
        assertFalse(s.canUndo());
    }

    @Test
    void undoRestoresTheFileAndShowsThatClipAgain() throws Exception {
        TaggingSession s = TaggingSession.open(dir);
        s.clickAt(10, 50);
        s.skip();

        assertTrue(s.undo());
        assertEquals(1, s.currentIndex());
        assertEquals(ClipState.UNTAGGED, s.state(1));
        assertTrue(s.undo());

        assertEquals(0, s.currentIndex());
        assertNull(tagIn("a"));
        assertFalse(s.undo());
    }

    @Test
    void reopeningResumesWhereTheUserWasAndShowsTaggedAndSkippedClips() throws Exception {
        TaggingSession first = TaggingSession.open(dir);
        first.clickAt(10, 50);
        first.skip();

        TaggingSession again = TaggingSession.open(dir);

        assertEquals(2, again.currentIndex());
        assertEquals(ClipState.TAGGED_MANUAL, again.state(0));
        assertEquals(ClipState.SKIPPED, again.state(1));
        assertEquals(ClipState.UNTAGGED, again.state(2));
        assertTrue(again.status().startsWith("1 of 3 clips tagged, 1 skipped"), again.status());
    }

    @Test
    void firstOpeningStartsAtTheFirstUntaggedClip() throws Exception {
        CentreLineRecording a = CentreLineFile.read(dir.resolve("a" + CentreLineFile.SUFFIX));
        CentreLineFile.write(dir.resolve("a" + CentreLineFile.SUFFIX), a.withHeadTag(new HeadTag(1, 10, 50, HeadTag.Source.AUTO, 0.7)));

        TaggingSession s = TaggingSession.open(dir);

        assertEquals(1, s.currentIndex());
        assertEquals(ClipState.TAGGED_AUTO, s.state(0));
    }

    @Test
    void arrowNavigationStaysWithinTheClips() throws Exception {
        TaggingSession s = TaggingSession.open(dir);

        s.previous();
        assertEquals(0, s.currentIndex());
        s.next();
        s.next();
        s.next();

        assertEquals(2, s.currentIndex());
    }
}
