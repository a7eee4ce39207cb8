package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.skeleton.FrameStatus;

/**
 * The relative length check against the worm's recent lengths: a body lying on itself for many
 * frames (stood in for by a shorter bar: the check sees only the path's length) stays {@code
 * too_short} however long it lasts, up to the longest a coil may last ({@code coils.maxGapFrames});
 * after that the reference starts afresh and follows the new length.
 */
class RelativeLengthTest {
    private static final int W = 240;
    private static final int H = 80;

    /** A dark bar 12 px wide and {@code lengthPx} long on a noisy light field. */
    private static GrayImage bar(int lengthPx, long seed) {
        Random rnd = new Random(seed);
        byte[] p = new byte[W * H];
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                double dx = Math.max(0, Math.max(40 - x, x - (40 + lengthPx)));
                boolean worm = Math.hypot(dx, y - 40) <= 6;
                p[y * W + x] = (byte) ((worm ? 60 : 200) + rnd.nextInt(7) - 3);
            }
        }
        return GrayImage.of(W, H, p);
    }

    private static FrameAnalyzer analyzer(int maxGapFrames) {
        AnalyzerConfig c = AnalyzerConfig.loader().load(null, List.of("coils.maxGapFrames=" + maxGapFrames));
        return new FrameAnalyzer(c, new Box(0, 0, W, H));
    }

    @Test
    void aBodyShortOfItsLengthForFortyFramesStaysTooShort() {
        FrameAnalyzer a = analyzer(300);
        for (int i = 0; i < 20; i++) {
            assertEquals(FrameStatus.OK, a.analyze(bar(150, i)).status(), "long frame " + i);
        }
        for (int i = 0; i < 40; i++) {
            assertEquals(FrameStatus.TOO_SHORT, a.analyze(bar(100, 100 + i)).status(), "short frame " + i);
        }
        assertEquals(FrameStatus.OK, a.analyze(bar(150, 999)).status(), "the body at its length again");
    }

    @Test
    void aShortRunLongerThanACoilMayLastStartsTheReferenceAfresh() {
        FrameAnalyzer a = analyzer(30);
        for (int i = 0; i < 20; i++) {
            a.analyze(bar(150, i));
        }
        for (int i = 0; i < 50; i++) {
            assertEquals(i < 30 ? FrameStatus.TOO_SHORT : FrameStatus.OK, a.analyze(bar(100, 100 + i)).status(),
                    "short frame " + i);
        }
    }
}
