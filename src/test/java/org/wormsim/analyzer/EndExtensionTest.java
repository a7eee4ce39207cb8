package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.junit.jupiter.api.Test;
import org.wormsim.base.BinaryImage;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.MatImages;

class EndExtensionTest {
    private static final EndExtension EXTEND = new EndExtension(new EndExtension.Settings(true, 1.0, 3.0));
    private static final Thinning THIN = new Thinning(new Thinning.Settings(Thinning.Algorithm.GUO_HALL));

    private static final String[] BAR = {
        "..............................",
        ".############################.",
        ".############################.",
        ".############################.",
        ".############################.",
        ".############################.",
        "..............................",
    };

    private static final String[] BENT = {
        ".................................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".#####...........................",
        ".##############################..",
        ".##############################..",
        ".##############################..",
        ".##############################..",
        ".##############################..",
        ".................................",
    };

    /** The box of a mask drawn black (0) on white (255), the field white. */
    static WormPatch patch(BinaryImage mask) {
        try (Mat m = MatImages.toMat(mask); Mat gray = new Mat(); Mat levels = new Mat(m.rows(), m.cols(), opencv_core.CV_32F,
                new Scalar(255.0))) {
            opencv_core.bitwise_not(m, gray);
            return WormPatch.of(m, gray, levels);
        }
    }

    private static Spine centreLine(BinaryImage mask) {
        EndpointPruning.Result r;
        try (Mat m = MatImages.toMat(mask); Mat thin = THIN.apply(m)) {
            r = new EndpointPruning().apply(thin);
        }
        assertEquals(FrameStatus.OK, r.status());
        return r.path();
    }

    @Test
    void thickBarPathReachesBothEndsOfTheBar() {
        BinaryImage bar = BinaryImage.fromAscii(BAR);
        Spine thin = centreLine(bar);
        double minX = Math.min(thin.x(0), thin.x(thin.size() - 1));
        assertTrue(minX >= 2, "thinning alone stops short of the end: " + minX);
        Spine p = EXTEND.apply(thin, patch(bar));
        double x0 = Math.min(p.x(0), p.x(p.size() - 1));
        double x1 = Math.max(p.x(0), p.x(p.size() - 1));
        // the bar's pixels span x = 1 … 28, so its edges are at 0.5 and 28.5
        assertEquals(0.5, x0, 0.2, "left tip on the bar's edge");
        assertEquals(28.5, x1, 0.2, "right tip on the bar's edge");
        assertEquals(3, p.y(0), 0.01, "the tips stay on the axis");
        assertEquals(3, p.y(p.size() - 1), 0.01, "the tips stay on the axis");
        for (int i = 1; i < p.size(); i++) {
            double step = Math.hypot(p.x(i) - p.x(i - 1), p.y(i) - p.y(i - 1));
            assertTrue(step > 0 && step <= Math.sqrt(2) + 1e-9, "points at most one diagonal step apart: " + step);
        }
    }

    @Test
    void bentWormShapeIsExtendedAlongEachEndsOwnDirection() {
        BinaryImage l = BinaryImage.fromAscii(BENT);
        Spine thin = centreLine(l);
        Spine p = EXTEND.apply(thin, patch(l));
        // one end points up (x = 3, tip on y = 0.5), the other right (y = 20, tip on x = 30.5)
        Spine up = p.y(0) < p.y(p.size() - 1) ? p : p.reversed();
        assertEquals(0.5, up.y(0), 0.3, "upper tip on the mask's top edge");
        assertEquals(3, up.x(0), 0.6, "upper tip on the vertical arm's axis");
        int last = up.size() - 1;
        assertEquals(30.5, up.x(last), 0.3, "right tip on the mask's right edge");
        assertEquals(20, up.y(last), 0.6, "right tip on the horizontal arm's axis");
        assertTrue(p.length() > thin.length() + 4, "both ends grew: " + thin.length() + " -> " + p.length());
    }

    @Test
    void extensionLeavesItsInputsUntouchedAndCanBeSwitchedOff() {
        BinaryImage bar = BinaryImage.fromAscii(BAR);
        Spine thin = centreLine(bar);
        Spine copy = Spine.of(thin.toArray());
        EXTEND.apply(thin, patch(bar));
        assertEquals(copy, thin, "path unchanged");
        assertEquals(BinaryImage.fromAscii(BAR), bar, "mask unchanged");
        Spine off = new EndExtension(new EndExtension.Settings(false, 1.0, 3.0)).apply(thin, patch(bar));
        assertEquals(thin, off);
    }

    @Test
    void extensionIsCappedAtTheConfiguredNumberOfHalfWidthsBeyondThePathsEnd() {
        BinaryImage bar = BinaryImage.fromAscii(BAR);
        Spine thin = Spine.of(new double[] {8, 3, 9, 3, 10, 3, 11, 3, 12, 3, 13, 3, 14, 3, 15, 3, 16, 3, 17, 3, 18, 3,
            19, 3, 20, 3});
        WormPatch patch = patch(bar);
        double h = EndExtension.medianHalfWidth(thin, patch);
        Spine p = new EndExtension(new EndExtension.Settings(true, 1.0, 0.5)).apply(thin, patch);
        assertEquals(3, h, 0.01, "the bar is 5 px wide: its centre line lies 3 px from the field (pixel centres)");
        assertEquals(8 - 0.5 * h, Math.min(p.x(0), p.x(p.size() - 1)), 1e-6);
        assertEquals(20 + 0.5 * h, Math.max(p.x(0), p.x(p.size() - 1)), 1e-6);
    }

    @Test
    void chordCentringPutsTheLineOfAnEvenWidthBarOnItsMiddle() {
        String[] rows = new String[10];
        for (int y = 0; y < rows.length; y++) {
            rows[y] = y >= 1 && y <= 8 ? "." + "#".repeat(38) + "." : ".".repeat(40);
        }
        BinaryImage bar = BinaryImage.fromAscii(rows);
        Spine thin = centreLine(bar);
        WormPatch patch = patch(bar);
        Spine c = new ChordCentring().apply(thin, patch);
        // rows 1 … 8 are set, so the bar's edges are at y = 0.5 and 8.5 and its middle at 4.5
        for (int i = 0; i < c.size(); i++) {
            if (c.x(i) > 8 && c.x(i) < 31) {
                assertEquals(4.5, c.y(i), 0.05, "point " + i + " of " + c.size() + " at x " + c.x(i));
            }
        }
        assertTrue(Math.abs(thin.y(thin.size() / 2) - 4.5) >= 0.5, "thinning alone is on a pixel row");
    }
}
