package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Box;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

class TagAndSkeletonizeCommandTest {
    @TempDir
    Path dir;

    /** A 300 px worm crawling toward +x, path order flipped every 4 frames; returns the first head. */
    private Path centreLineFile(String name, double umPerPx) throws Exception {
        SyntheticWorm worm = new SyntheticWorm(300, 20, 0.6, 0.4);
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 60; i++) {
            Spine s = worm.at(i / 10.0, SyntheticWorm.uniform(150));
            frames.add(i == 30 ? new CentreLineFrame(i, i / 10.0, FrameStatus.NO_WORM, null)
                    : new CentreLineFrame(i, i / 10.0, FrameStatus.OK, (i / 4) % 2 == 1 ? s.reversed() : s));
        }
        Path f = dir.resolve("clips").resolve(name + CentreLineFile.SUFFIX);
        CentreLineFile.write(f, new CentreLineRecording("video.avi", 3000, 1000, new Box(0, 0, 3000, 1000), 10, umPerPx,
                Map.of("analyzer", "test"), frames, null));
        return f;
    }

    /** A worm lying still: no cue says which end is the head. */
    private Path stillCentreLineFile(String name) throws Exception {
        Spine s = new SyntheticWorm(300, 20, 0.6, 0.4).at(0, SyntheticWorm.uniform(150));
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 60; i++) {
            frames.add(new CentreLineFrame(i, i / 10.0, FrameStatus.OK, s));
        }
        Path f = dir.resolve("clips").resolve(name + CentreLineFile.SUFFIX);
        CentreLineFile.write(f, new CentreLineRecording("video.avi", 3000, 1000, new Box(0, 0, 3000, 1000), 10, Double.NaN,
                Map.of("analyzer", "test"), frames, null));
        return f;
    }

    @Test
    void autoListsTheClipsAPersonMustTagAndTheWindowOpensJustThose() throws Exception {
        Path crawling = centreLineFile("a", Double.NaN);
        Path still = stillCentreLineFile("b");

        CliRun r = CliRun.of("tag", dir.resolve("clips").toString(), "--auto");

        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("cues for this head: wave +"), r.out());
        assertTrue(r.out().contains("1 of 2 clips need a person"), r.out());
        assertTrue(r.out().contains("\n  " + still + "\n"), r.out());
        assertTrue(CentreLineFile.read(crawling).headTag().confidence() >= org.wormsim.headtag.AutoHead.PERSON_BELOW);
        var session = org.wormsim.headtag.TaggingSession.open(dir.resolve("clips"),
                org.wormsim.headtag.AutoHead::needsPerson);
        assertEquals(1, session.size());
        assertEquals(still.getFileName().toString(), session.clip(0).name());
    }

    @Test
    void autoTagsEveryReadableClipThenNamesTheUnreadableOnesAndExitsOne() throws Exception {
        Path broken = dir.resolve("clips").resolve("a" + CentreLineFile.SUFFIX);
        Files.createDirectories(broken.getParent());
        Files.writeString(broken, "not a centre-line file\n");
        Path crawling = centreLineFile("b", Double.NaN);
        Path still = stillCentreLineFile("c");

        CliRun r = CliRun.of("tag", dir.resolve("clips").toString(), "--auto");

        assertEquals(1, r.exit(), r.out() + r.err());
        assertTrue(CentreLineFile.read(crawling).headTag() != null, "the clip after the broken one is tagged");
        assertTrue(CentreLineFile.read(still).headTag() != null, r.out());
        assertTrue(r.out().contains("2 of 3 clips done, 1 failed:\n  FAILED " + broken), r.out());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().startsWith("wormsim: " + broken), r.err());
        CliRun one = CliRun.of("tag", broken.toString(), "--auto");
        assertEquals(2, one.exit(), "one file that fails is a user error: " + one.err());
        assertEquals(1, one.errLines(), one.err());
    }

    private static double[] ends(Path body) {
        Spine p = CentreLineFile.read(body).frames().get(0).pathPx();
        return new double[] {p.x(0), p.y(0), p.x(p.size() - 1), p.y(p.size() - 1)};
    }

    @Test
    void untaggedCentreLineFileIsRefusedWithHowToTag() throws Exception {
        Path body = centreLineFile("a", Double.NaN);

        CliRun r = CliRun.of("skeletonize", body.toString(), "--out", dir.resolve("out").toString());

        assertEquals(2, r.exit());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("no head tag") && r.err().contains("wormsim tag"), r.err());
    }

    @Test
    void manualTagThenSkeletonizeGivesHeadFirstTable1SkeletonsInMicrometres() throws Exception {
        Path body = centreLineFile("a", 2.0);
        double[] e = ends(body);

        CliRun tag = CliRun.of("tag", body.toString(), "--head", (e[0] + 3) + "," + (e[1] - 2));
        CliRun sk = CliRun.of("skeletonize", dir.resolve("clips").toString(), "--out", dir.resolve("out").toString());

        assertEquals(0, tag.exit(), tag.err());
        HeadTag t = CentreLineFile.read(body).headTag();
        assertEquals(HeadTag.Source.MANUAL, t.source());
        assertEquals(e[0], t.xPx(), 1e-9, "the tag records the end nearest the click");
        assertEquals(0, sk.exit(), sk.err());
        SkeletonSeries s = SkeletonFile.read(dir.resolve("out/a.skeleton.csv"));
        assertEquals(26, s.points());
        assertEquals("table1", s.segmentation());
        assertEquals("um", s.unit().token());
        for (var f : s.frames()) {
            if (f.ok()) {
                assertTrue(f.spine().x(0) > f.spine().x(25), "head (leading, larger x) first in frame " + f.index());
            }
        }
        assertEquals(FrameStatus.NO_WORM, s.frames().get(30).status());
        String wcon = Files.readString(dir.resolve("out/a.wcon"));
        assertTrue(wcon.contains("\"head\" : \"L\""), wcon.substring(0, 200));
    }

    @Test
    void uniformOptionGivesNPlusOnePointsInPixelsWithoutPixelSize() throws Exception {
        Path body = centreLineFile("a", Double.NaN);
        double[] e = ends(body);
        CliRun.of("tag", body.toString(), "--head", e[0] + "," + e[1]);

        CliRun sk = CliRun.of("skeletonize", body.toString(), "--uniform", "10", "--out", dir.resolve("out").toString());

        assertEquals(0, sk.exit(), sk.err());
        SkeletonSeries s = SkeletonFile.read(dir.resolve("out/a.skeleton.csv"));
        assertEquals(11, s.points());
        assertEquals("px", s.unit().token());
        assertEquals("uniform", s.segmentation());
    }

    @Test
    void headPointAwayFromBothEndsIsRefused() throws Exception {
        Path body = centreLineFile("a", Double.NaN);
        Spine p = CentreLineFile.read(body).frames().get(0).pathPx();
        int mid = p.size() / 2;

        CliRun r = CliRun.of("tag", body.toString(), "--head", p.x(mid) + "," + p.y(mid));

        assertEquals(2, r.exit());
        assertTrue(r.err().contains("not clearly at one end"), r.err());
        assertEquals(null, CentreLineFile.read(body).headTag());
    }

    @Test
    void autoTagsEveryClipOfAFolderButKeepsManualTags() throws Exception {
        Path a = centreLineFile("a", Double.NaN);
        Path b = centreLineFile("b", Double.NaN);
        double[] e = ends(b);
        CliRun.of("tag", b.toString(), "--head", e[2] + "," + e[3]);

        CliRun r = CliRun.of("tag", dir.resolve("clips").toString(), "--auto");

        assertEquals(0, r.exit(), r.err());
        HeadTag ta = CentreLineFile.read(a).headTag();
        assertEquals(HeadTag.Source.AUTO, ta.source());
        assertTrue(ta.confidence() > 0.5, "confidence " + ta.confidence());
        Spine first = CentreLineFile.read(a).frames().stream().filter(f -> f.index() == ta.frame()).findFirst()
                .orElseThrow().pathPx();
        assertEquals(Math.max(first.x(0), first.x(first.size() - 1)), ta.xPx(), 1e-9, "leading end");
        assertEquals(HeadTag.Source.MANUAL, CentreLineFile.read(b).headTag().source());
        assertTrue(r.out().contains("manual tag, kept"), r.out());
    }
}
