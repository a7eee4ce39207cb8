package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.bytedeco.opencv.opencv_core.Mat;
import org.junit.jupiter.api.Test;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.base.ConfigException;
import org.wormsim.video.MatImages;

/**
 * {@link WormRegions}: ribbons are worm-shaped whatever their shape, a round blob is not, specks
 * and regions far smaller than the largest worm are left out.
 */
class WormRegionsTest {
    /** A straight worm (top), a ring-shaped coiled worm (left), a round blob of debris (right), a speck. */
    private static final String[] FIELD = {
        "..................................",
        ".##########################.......",
        ".##########################.......",
        "..................................",
        "..#######................####.....",
        "..#.....#...............######....",
        "..#.....#...............######....",
        "..#.....#...............######....",
        "..#.....#................####.....",
        "..#######.........................",
        "...............#..................",
    };

    private static List<WormRegions.Region> regions(WormRegions.Settings s, String[] rows) {
        try (Mat m = MatImages.toMat(BinaryImage.fromAscii(rows))) {
            return new WormRegions(s).apply(m, Double.NaN);
        }
    }

    @Test
    void ribbonsOfAnyShapeAreWormShapedAndARoundBlobIsNot() {
        List<WormRegions.Region> r = regions(new WormRegions.Settings(5, 10_000, 4, 0), FIELD);
        assertEquals(3, r.size(), "the straight worm, the ring and the blob; the one-pixel speck is under minAreaPx");
        assertEquals(List.of(true, true, false), r.stream().map(WormRegions.Region::wormShaped).toList());
        assertEquals(new Box(1, 1, 26, 2), r.get(0).box());
        assertEquals(52, r.get(0).areaPx());
        assertEquals(13.5, r.get(0).xPx(), 1e-9);
        assertEquals(1.5, r.get(0).yPx(), 1e-9);
        assertEquals(52 * 52 / (4.0 * 52), r.get(0).elongation(), 1e-9, "every pixel of a 2-px ribbon is on its boundary");
        assertEquals(new Box(2, 4, 7, 6), r.get(1).box(), "a coil is a ribbon too");
        for (WormRegions.Region q : r) {
            q.close();
        }
    }

    @Test
    void aRoundBlobsElongationIsBelowAWormsThreshold() {
        List<WormRegions.Region> r = regions(new WormRegions.Settings(5, 10_000, 0, 0), FIELD);
        WormRegions.Region disc = r.stream().filter(q -> q.box().x() > 20).findFirst().orElseThrow();
        assertTrue(disc.elongation() < 4, "a disc's boundary pixels number less than its perimeter: " + disc.elongation());
        r.forEach(WormRegions.Region::close);
    }

    @Test
    void regionsFarSmallerThanTheLargestWormAreLeftOut() {
        List<WormRegions.Region> r = regions(new WormRegions.Settings(5, 10_000, 4, 0.6), FIELD);
        assertEquals(1, r.size(), "the ring's 22 px are under 0.6 of the straight worm's 52");
        r.forEach(WormRegions.Region::close);
    }

    @Test
    void aWormsKnownAreaNotAClusterDecidesWhatIsTooSmall() {
        try (Mat m = MatImages.toMat(BinaryImage.fromAscii(FIELD))) {
            List<WormRegions.Region> r = new WormRegions(new WormRegions.Settings(5, 10_000, 4, 0.6)).apply(m, 30);
            assertEquals(3, r.size(), "with worms of 30 px known, the ring of 22 and the blob of 26 are kept (0.6 × 30 = 18),"
                    + " though under 0.6 of the largest region's 52");
            r.forEach(WormRegions.Region::close);
        }
    }

    @Test
    void theMaskHoldsOnlyItsOwnRegion() {
        List<WormRegions.Region> r = regions(new WormRegions.Settings(5, 10_000, 4, 0), FIELD);
        BinaryImage ring = MatImages.binary(r.get(1).mask());
        assertEquals(22, ring.count());
        assertTrue(ring.get(0, 0) && !ring.get(3, 3));
        r.forEach(WormRegions.Region::close);
    }

    @Test
    void settingsNameTheFieldTheyRefuse() {
        ConfigException e = assertThrows(ConfigException.class, () -> new WormRegions.Settings(5, 10, -1, 0));
        assertTrue(e.getMessage().startsWith("minElongation"), e.getMessage());
        e = assertThrows(ConfigException.class, () -> new WormRegions.Settings(5, 10, 4, 1.5));
        assertTrue(e.getMessage().startsWith("minAreaOfWorm"), e.getMessage());
    }
}
