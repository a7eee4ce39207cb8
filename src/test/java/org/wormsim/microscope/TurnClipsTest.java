package org.wormsim.microscope;

import org.wormsim.control.BendTrack;
import org.wormsim.io.Kymogram;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.skeleton.Bends;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * The turn clips' ground truth is the kymogram's turn: the omega clip's joint angles are the
 * kymogram's, resampled onto the model's joints, and its ends meet; the delta clip's centre line
 * crosses itself through the turn. Each body width and look renders with the whole worm in view.
 */
class TurnClipsTest {
    private final Body body = ModelConfigs.defaults().body();
    private final Kymogram kymogram = Kymogram.read(TurnClips.KYMOGRAM, ClipWriter.MAX_FRAMES);

    /**
     * Bend tolerance of joint {@code k} (0-based), rad. The skeleton file rounds each coordinate to
     * 0.001 px, so each point moves by at most ε = 0.0005·√2 px; a segment l px long then turns by
     * at most 2ε / l, and a bend between segments of l₁ and l₂ px is off by at most 2ε (1/l₁ + 1/l₂).
     */
    private double toleranceRad(int k, double umPerPx) {
        double eps = 0.0005 * Math.sqrt(2);
        return 2 * eps * (umPerPx / body.segment(k).lengthUm() + umPerPx / body.segment(k + 1).lengthUm()) + 1e-9;
    }

    /**
     * At 5 px wide, the coarsest the clips come, every frame's bends are the kymogram's frame
     * 320 + k resampled (the pixel frame's y points down, so every bend changes sign), and the
     * body closes: its two ends come within one body width of each other.
     */
    @Test
    void theOmegaClipsTruthHasTheKymogramsAnglesAndItsEndsMeet(@TempDir Path dir) throws Exception {
        TurnClips.Clip clip = TurnClips.render(dir, TurnClips.Turn.OMEGA, 5, TurnClips.Look.STANDARD);
        SkeletonSeries truth = clip.truth();
        assertEquals(80, truth.okCount(), "every frame with the whole worm in view");
        assertEquals(TurnClips.FPS, truth.fps(), 1e-9);
        double worst = 0;
        double closest = Double.MAX_VALUE;
        for (SkeletonFrame f : truth.frames()) {
            double[] want = BendTrack.resample(kymogram.angles(TurnClips.FIRST_FRAME + f.index()), body);
            for (int k = 0; k < want.length; k++) {
                double err = Math.abs(-Bends.bend(f.spine(), k + 1) - want[k]);
                assertTrue(err <= toleranceRad(k, clip.umPerPx()), "frame " + f.index() + " joint " + (k + 1) + " off by "
                        + err + " rad > " + toleranceRad(k, clip.umPerPx()));
                worst = Math.max(worst, err);
            }
            Spine s = f.spine();
            closest = Math.min(closest, Math.hypot(s.x(0) - s.x(s.size() - 1), s.y(0) - s.y(s.size() - 1)));
        }
        System.out.printf(Locale.ROOT, "omega: worst bend error %.2g rad, ends %.1f px apart at closest (body %.0f px wide)%n",
                worst, closest, clip.bodyWidthPx());
        assertTrue(closest < clip.bodyWidthPx(), "ends " + closest + " px apart at closest");
        assertTrue(Files.size(clip.video()) > 0);
    }

    /** The delta turn's loop crosses the centre line in a run of at least 40 frames, the omega's in at most 15. */
    @Test
    void theDeltaClipsTruthCrossesItselfThroughTheTurn(@TempDir Path dir) throws Exception {
        TurnClips.Clip delta = TurnClips.render(dir, TurnClips.Turn.DELTA, 25, TurnClips.Look.HALO);
        SkeletonSeries truth = delta.truth();
        assertEquals(80, truth.okCount(), "every frame with the whole worm in view");
        assertTrue(truth.provenance().get("appearance").contains("halo_um=16.0000"), truth.provenance().toString());
        int run = longestCrossingRun(truth);
        int omega = longestCrossingRun(TurnClips.render(dir, TurnClips.Turn.OMEGA, 25, TurnClips.Look.LIGHT_CORE).truth());
        System.out.printf(Locale.ROOT, "longest run of self-crossing frames: delta %d, omega %d%n", run, omega);
        assertTrue(run >= 40, "delta crosses itself in a run of " + run + " frames");
        assertTrue(omega <= 15, "omega crosses itself in a run of " + omega + " frames");
    }

    @Test
    void unevenLightAtFivePixelsKeepsTheWholeWormInView(@TempDir Path dir) throws Exception {
        TurnClips.Clip clip = TurnClips.render(dir, TurnClips.Turn.DELTA, 5, TurnClips.Look.UNEVEN_LIGHT);
        SkeletonSeries truth = clip.truth();
        assertEquals(80, truth.okCount());
        assertTrue(truth.provenance().get("optics").contains("vignette=0.350000 tilt=0.300000"), truth.provenance().toString());
        assertEquals(TurnClips.DELTA_GAIN, Double.parseDouble(truth.provenance().get("posture_gain")), 1e-9);
    }

    /** Most consecutive frames whose centre line crosses itself. */
    static int longestCrossingRun(SkeletonSeries truth) {
        int best = 0;
        int run = 0;
        for (SkeletonFrame f : truth.frames()) {
            run = crosses(f.spine()) ? run + 1 : 0;
            best = Math.max(best, run);
        }
        return best;
    }

    /** Whether two non-adjacent segments of {@code s} cross. */
    static boolean crosses(Spine s) {
        for (int i = 0; i + 1 < s.size(); i++) {
            for (int j = i + 2; j + 1 < s.size(); j++) {
                if (side(s, i, j) * side(s, i, j + 1) < 0 && side(s, j, i) * side(s, j, i + 1) < 0) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Sign of point {@code p} relative to the line through segment {@code i}. */
    private static double side(Spine s, int i, int p) {
        return Math.signum((s.x(i + 1) - s.x(i)) * (s.y(p) - s.y(i)) - (s.y(i + 1) - s.y(i)) * (s.x(p) - s.x(i)));
    }
}
