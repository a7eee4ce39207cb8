package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.junit.jupiter.api.Test;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.MatImages;

class StagesTest {
    private static final Thinning GUO_HALL = new Thinning(new Thinning.Settings(Thinning.Algorithm.GUO_HALL));
    private static final Thinning ZHANG_SUEN = new Thinning(new Thinning.Settings(Thinning.Algorithm.ZHANG_SUEN));

    private static final String[] THICK_LINE = {
        "..........................",
        ".########################.",
        ".########################.",
        ".########################.",
        "..........................",
    };

    private static final String[] RING = {
        "...........",
        "...#####...",
        "..##...##..",
        ".##.....##.",
        ".#.......#.",
        ".#.......#.",
        ".#.......#.",
        ".##.....##.",
        "..##...##..",
        "...#####...",
        "...........",
    };

    @Test
    void thickLineThinsToOnePixelWideAndKeepsItsEnds() {
        for (Thinning t : new Thinning[] {GUO_HALL, ZHANG_SUEN}) {
            BinaryImage s = thin(t, BinaryImage.fromAscii(THICK_LINE));
            assertOnePixelWide(s);
            Box b = s.bounds();
            assertTrue(b.x() <= 3 && b.right() >= 23, "ends kept within the half-width + 1 px:\n" + s);
            assertEquals(1, b.h(), "a straight line stays straight:\n" + s);
        }
    }

    @Test
    void twoPixelLineThinsToOnePixelWideAndKeepsItsEnds() {
        BinaryImage s = thin(GUO_HALL, BinaryImage.fromAscii(
                "....................",
                ".##################.",
                ".##################.",
                "...................."));
        assertOnePixelWide(s);
        Box b = s.bounds();
        assertTrue(b.x() <= 2 && b.right() >= 18, "ends kept:\n" + s);
    }

    @Test
    void twoPixelDiagonalLineThinsToOneConnectedPixelLine() {
        String[] rows = new String[12];
        for (int y = 0; y < 12; y++) {
            StringBuilder r = new StringBuilder(".".repeat(14));
            r.setCharAt(y + 1, '#');
            r.setCharAt(y + 2, '#');
            rows[y] = r.toString();
        }
        BinaryImage s = thin(GUO_HALL, BinaryImage.fromAscii(rows));
        assertOnePixelWide(s);
        EndpointPruning.Result p = new EndpointPruning().apply(s);
        assertEquals(FrameStatus.OK, p.status());
        assertEquals(s.count(), p.path().size(), "no side branches:\n" + s);
        assertTrue(p.path().length() > 13, "ends kept, length " + p.path().length());
    }

    @Test
    void thinnedLineHasNoStairSteps() {
        BinaryImage staircase = BinaryImage.fromAscii(
                "........",
                ".##.....",
                "..##....",
                "...##...",
                "....##..",
                "........");
        BinaryImage s = thin(GUO_HALL, staircase);
        assertOnePixelWide(s);
        for (int y = 0; y < s.height(); y++) {
            for (int x = 0; x < s.width(); x++) {
                if (s.get(x, y)) {
                    boolean corner = (s.get(x, y - 1) || s.get(x, y + 1)) && (s.get(x - 1, y) || s.get(x + 1, y));
                    assertFalse(corner, "4-connected corner at " + x + "," + y + ":\n" + s);
                }
            }
        }
    }

    @Test
    void ringStaysARingUntilHolesAreFilledThenBecomesADisc() {
        BinaryImage ring = BinaryImage.fromAscii(RING);
        BinaryImage kept = largest(ring);
        assertEquals(ring, kept, "the ring is one region");
        BinaryImage skel = thin(GUO_HALL, kept);
        assertEquals(FrameStatus.LOOP, new EndpointPruning().apply(skel).status(), "a ring thins to a loop:\n" + skel);
        BinaryImage disc = filled(kept);
        assertTrue(disc.get(5, 5) && disc.get(3, 4), "centre filled:\n" + disc);
        assertEquals(ring.count() + 37, disc.count(), "exactly the hole was filled:\n" + disc);
        EndpointPruning.Result after = new EndpointPruning().apply(thin(GUO_HALL, disc));
        assertEquals(FrameStatus.OK, after.status(), "a disc thins to a dot or a short line");
    }

    @Test
    void loopDetectionTellsEnclosedAgarFromASmallCoreHole() {
        BinaryImage ring = BinaryImage.fromAscii(RING);
        assertTrue(loop(3, ring));
        BinaryImage thinCore = BinaryImage.fromAscii(
                "............",
                ".##########.",
                ".#........#.",
                ".##########.",
                "............");
        assertFalse(loop(2, thinCore));
    }

    @Test
    void loopDetectionTellsALightCoreInsideADarkRimFromAgarInsideACoil() {
        BinaryImage lightCore = BinaryImage.fromAscii(
                "........................",
                ".######################.",
                ".#####............#####.",
                ".#####............#####.",
                ".#####............#####.",
                ".#####............#####.",
                ".#####............#####.",
                ".######################.",
                "........................");
        assertFalse(loop(3, lightCore), "a 1-px rim round a core, beside 7-px solid ends, is one body");
        BinaryImage coil = BinaryImage.fromAscii(
                "...............",
                "...#########...",
                "..###########..",
                ".#####...#####.",
                ".####.....####.",
                ".###.......###.",
                ".###.......###.",
                ".###.......###.",
                ".####.....####.",
                ".#####...#####.",
                "..###########..",
                "...#########...",
                "...............");
        assertTrue(loop(3, coil), "a body 3 px thick all round a hole encloses agar");
    }

    @Test
    void openingCutsAThinTrackOffABodyAndKeepsTheBody() {
        BinaryImage in = BinaryImage.fromAscii(
                "..............",
                ".#####........",
                ".#####........",
                ".#############",
                ".#####........",
                ".#####........",
                "..............");
        BinaryImage out = opened(1, in);
        assertEquals(BinaryImage.fromAscii(
                "..............",
                ".#####........",
                ".#####........",
                ".#####........",
                ".#####........",
                ".#####........",
                ".............."), out);
        assertEquals(in, opened(0, in));
    }

    @Test
    void ofThreeBlobsTheLargestSurvives() {
        BinaryImage in = BinaryImage.fromAscii(
                "##......###",
                "##......###",
                "........###",
                "...#.......",
                "..###......",
                "...#.......");
        BinaryImage out = largest(in);
        assertEquals(9, out.count());
        assertTrue(out.get(9, 1) && !out.get(0, 0) && !out.get(3, 4));
    }

    @Test
    void diagonalNeighboursBelongToOneRegion() {
        BinaryImage in = BinaryImage.fromAscii(
                "#....",
                ".#...",
                "..#..",
                "....#");
        assertEquals(3, largest(in).count());
    }

    @Test
    void tSkeletonPrunesToItsLongestEndpointPath() {
        BinaryImage t = BinaryImage.fromAscii(
                "...............",
                ".#############.",
                ".......#.......",
                ".......#.......",
                ".......#.......",
                "...............");
        EndpointPruning.Result r = new EndpointPruning().apply(t);
        assertEquals(FrameStatus.OK, r.status());
        Spine p = r.path();
        assertEquals(13, p.size());
        assertEquals(12.0, p.length(), 1e-9);
        assertEquals(1, p.y(0));
        assertEquals(1, p.y(p.size() - 1));
        assertEquals(12, Math.abs(p.x(0) - p.x(p.size() - 1)));
    }

    @Test
    void ySkeletonPrunesToTheLongerArmAndStem() {
        BinaryImage y = BinaryImage.fromAscii(
                "#.......#..",
                ".#.....#...",
                "..#...#....",
                "...#.#.....",
                "....#......",
                "....#......",
                "....#......",
                "....#......",
                "....#......",
                "....#......",
                "....#......",
                "....#......",
                "....#......");
        EndpointPruning.Result r = new EndpointPruning().apply(y);
        Spine p = r.path();
        assertEquals(4 * Math.sqrt(2) + 8, p.length(), 1e-9, "one arm plus the stem beats arm to arm (8 sqrt 2)");
        assertEquals(12.0, Math.max(p.y(0), p.y(p.size() - 1)));
        assertEquals(0.0, Math.min(p.y(0), p.y(p.size() - 1)));
    }

    @Test
    void stagesDoNotMutateTheirInput() {
        BinaryImage ring = BinaryImage.fromAscii(RING);
        GrayImage g = GrayImage.fromAscii("99999", "90009", "99999");
        try (Mat m = MatImages.toMat(ring); Mat gm = MatImages.toMat(g)) {
            new LargestRegion().apply(m).close();
            new HoleFilling().apply(m).close();
            GUO_HALL.apply(m).close();
            ZHANG_SUEN.apply(m).close();
            new EndpointPruning().apply(m);
            try (Mat f = new HoleFilling().apply(m)) {
                new LoopDetection(new LoopDetection.Settings(2, 0.6)).apply(m, f);
            }
            new Opening(1).apply(m).close();
            assertEquals(ring, MatImages.binary(m));
            new LocalThreshold(new LocalThreshold.Settings(3, 6, 2, 0.3)).apply(gm).close();
            new PolarityDetection().apply(gm);
            assertEquals(g, MatImages.gray(gm));
        }
    }

    @Test
    void localRuleMarksADarkStripeOnALightField() {
        String[] rows = new String[9];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y >= 3 && y <= 5 ? "888822222222222288888" : "888888888898888888888";
        }
        BinaryImage b = local(new LocalThreshold.Settings(5, 6, 2, 0.3), GrayImage.fromAscii(rows));
        assertTrue(b.get(10, 4) && b.get(5, 3) && b.get(15, 5), "stripe is worm:\n" + b);
        assertFalse(b.get(10, 0) || b.get(10, 8) || b.get(1, 4), "field is not:\n" + b);
    }

    @Test
    void localRuleLeavesOutAFaintTrackAttachedToTheWorm() {
        String[] rows = new String[21];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y >= 9 && y <= 11 ? "888111111111117777777888888" : "888888888888888888888888888";
        }
        BinaryImage with = local(new LocalThreshold.Settings(5, 6, 2, 0.3), GrayImage.fromAscii(rows));
        BinaryImage without = local(new LocalThreshold.Settings(5, 6, 2, 0), GrayImage.fromAscii(rows));
        assertTrue(with.get(7, 10) && without.get(7, 10), "the worm is worm:\n" + with);
        assertTrue(without.get(17, 10), "28 levels below a noiseless field pass the noise rule alone:\n" + without);
        assertFalse(with.get(17, 10) || with.get(16, 10), "a track at 1/7 of the worm's contrast is not worm:\n" + with);
    }

    @Test
    void polarityDetectionSeesALightWormOnBlack() {
        String[] rows = new String[9];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y >= 3 && y <= 5 ? "000066666666666600000" : "000000000000000000000";
        }
        assertTrue(light(GrayImage.fromAscii(rows)));
        for (int y = 0; y < rows.length; y++) {
            rows[y] = rows[y].replace('0', '9').replace('6', '3');
        }
        assertFalse(light(GrayImage.fromAscii(rows)), "a dark worm on white");
    }

    private static BinaryImage thin(Thinning t, BinaryImage in) {
        try (Mat m = MatImages.toMat(in); Mat out = t.apply(m)) {
            return MatImages.binary(out);
        }
    }

    private static BinaryImage largest(BinaryImage in) {
        try (Mat m = MatImages.toMat(in); LargestRegion.Region r = new LargestRegion().apply(m); Mat full = Mat.zeros(m.size(),
                opencv_core.CV_8UC1).asMat(); Rect box = new Rect(r.box().x(), r.box().y(), r.box().w(), r.box().h());
                Mat view = new Mat(full, box)) {
            r.mask().copyTo(view);
            return MatImages.binary(full);
        }
    }

    private static BinaryImage filled(BinaryImage in) {
        try (Mat m = MatImages.toMat(in); Mat out = new HoleFilling().apply(m)) {
            return MatImages.binary(out);
        }
    }

    private static BinaryImage opened(int r, BinaryImage in) {
        try (Mat m = MatImages.toMat(in); Mat out = new Opening(r).apply(m)) {
            return MatImages.binary(out);
        }
    }

    private static boolean loop(int radius, BinaryImage worm) {
        try (Mat w = MatImages.toMat(worm); Mat f = new HoleFilling().apply(w)) {
            return new LoopDetection(new LoopDetection.Settings(radius, 0.6)).apply(w, f);
        }
    }

    private static BinaryImage local(LocalThreshold.Settings s, GrayImage g) {
        try (Mat m = MatImages.toMat(g); Mat out = new LocalThreshold(s).apply(m)) {
            return MatImages.binary(out);
        }
    }

    private static boolean light(GrayImage g) {
        try (Mat m = MatImages.toMat(g)) {
            return new PolarityDetection().apply(m);
        }
    }

    /** Every pixel has at most two 8-neighbours except at junctions, and no 2×2 block is full. */
    private static void assertOnePixelWide(BinaryImage s) {
        for (int y = 0; y < s.height() - 1; y++) {
            for (int x = 0; x < s.width() - 1; x++) {
                assertFalse(s.get(x, y) && s.get(x + 1, y) && s.get(x, y + 1) && s.get(x + 1, y + 1),
                        "2x2 block at " + x + "," + y + ":\n" + s);
            }
        }
        assertEquals(1, componentCount(s), "one 8-connected piece:\n" + s);
        for (int y = 0; y < s.height(); y++) {
            for (int x = 0; x < s.width(); x++) {
                if (s.get(x, y)) {
                    int n = 0;
                    for (int dy = -1; dy <= 1; dy++) {
                        for (int dx = -1; dx <= 1; dx++) {
                            if ((dx != 0 || dy != 0) && s.get(x + dx, y + dy)) {
                                n++;
                            }
                        }
                    }
                    assertTrue(n <= 2, "pixel " + x + "," + y + " has " + n + " neighbours:\n" + s);
                }
            }
        }
    }

    private static int componentCount(BinaryImage s) {
        try (Mat m = MatImages.toMat(s); Mat labels = new Mat()) {
            return opencv_imgproc.connectedComponents(m, labels, 8, opencv_core.CV_32S) - 1;
        }
    }
}
