package org.wormsim.microscope;

import org.wormsim.control.BendTrack;
import org.wormsim.io.Kymogram;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.FrameRange;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Segment;
import org.wormsim.model.WormConfig;

/** How {@link PostureMotion} maps a kymogram onto the model's body and moves it on the agar. */
class PostureMotionTest {
    private final WormConfig config = ModelConfigs.defaults();
    private final Body body = config.body();
    private final Kymogram kymogram = Kymogram.read(Path.of("data/broekmans-omega-turn/kymogram_omega-turn.csv"), 100_000);

    @Test
    void theExampleKymogramIsSixHundredFramesOfTwentyFourJoints() {
        assertEquals(600, kymogram.frameCount());
        assertEquals(24, kymogram.jointCount());
        assertEquals(0, kymogram.firstFrame());
        Kymogram turn = kymogram.select(FrameRange.parse("320:399"), "--posture-frames");
        assertEquals(80, turn.frameCount());
        assertArrayEquals(kymogram.angles(320), turn.angles(0));
    }

    @Test
    void onABodyCutAsTheKymogramsTheAnglesComeBackExactly() {
        List<Segment> equal = new ArrayList<>();
        for (int i = 0; i < 25; i++) {
            equal.add(new Segment(40, 40));
        }
        Body uniform = new Body(5e-9, equal);
        for (int f = 0; f < kymogram.frameCount(); f += 37) {
            assertArrayEquals(kymogram.angles(f), BendTrack.resample(kymogram.angles(f), uniform), 1e-12);
        }
    }

    /**
     * On the model's unequal segments each heading is the kymogram's heading interpolated at the
     * segment's midpoint, so it lies between the headings of the two kymogram segments whose
     * midpoints bracket it (a bound that needs no tolerance but rounding).
     */
    @Test
    void onTheModelsBodyEachHeadingLiesBetweenTheKymogramsHeadingsAroundIt() {
        for (int f = 0; f < kymogram.frameCount(); f += 13) {
            double[] a = kymogram.angles(f);
            double[] h = new double[25];
            for (int i = 1; i < 25; i++) {
                h[i] = h[i - 1] + a[i - 1];
            }
            double[] m = BendTrack.resample(a, body);
            double u0 = body.segment(0).lengthUm() / 2 / body.lengthUm() * 25 - 0.5;
            double heading = h[0] + u0 * (h[1] - h[0]); // the first segment's heading, interpolated
            double start = 0;
            for (int i = 0; i < body.segmentCount(); i++) {
                if (i > 0) {
                    heading += m[i - 1];
                }
                double u = (start + body.segment(i).lengthUm() / 2) / body.lengthUm() * 25 - 0.5;
                start += body.segment(i).lengthUm();
                int j = Math.max(0, Math.min(23, (int) Math.floor(u)));
                double lo = Math.min(h[j], h[j + 1]);
                double hi = Math.max(h[j], h[j + 1]);
                double sameSpan = u < 0 ? h[0] : u > 24 ? h[24] : Double.NaN;
                if (!Double.isNaN(sameSpan)) {
                    assertEquals(sameSpan, heading, 1e-12, "frame " + f + " segment " + i);
                } else {
                    assertTrue(heading >= lo - 1e-12 && heading <= hi + 1e-12,
                            "frame " + f + " segment " + i + ": " + heading + " outside [" + lo + ", " + hi + "]");
                }
            }
        }
    }

    /** With equal drag along and across, no net force means the length-weighted centroid never moves. */
    @Test
    void withIsotropicDragTheBodyDoesNotMoveNet() {
        List<BodyState> st = PostureMotion.states(kymogram, body, 1, 32, 1);
        double[] c0 = centroid(st.get(0));
        for (BodyState s : st) {
            double[] c = centroid(s);
            assertEquals(c0[0], c[0], 1e-6, "t = " + s.timeS());
            assertEquals(c0[1], c[1], 1e-6, "t = " + s.timeS());
        }
    }

    /**
     * The rule itself: between any two frames the agar's drag on the body (l (c_t u_t + c_n u_n)
     * on a segment of length l whose midpoint moves by u, and c_n l³/12 Δθ for its turn, c_t = 1,
     * c_n = 10) sums to zero force and torque, to 1e-8 of the drag's scale Σ c_n l |u|.
     */
    @Test
    void betweenFramesTheNetDragOnTheBodyIsZero() {
        double cn = 10;
        List<BodyState> st = PostureMotion.states(kymogram, body, 1, 32, cn);
        for (int k = 1; k < st.size(); k++) {
            BodyState a = st.get(k - 1);
            BodyState b = st.get(k);
            double[] c = centroid(b);
            double fx = 0;
            double fy = 0;
            double torque = 0;
            double scale = 0;
            for (int i = 0; i < body.segmentCount(); i++) {
                double l = body.segment(i).lengthUm();
                double hb = Math.atan2(b.point(i + 1, 1) - b.point(i, 1), b.point(i + 1, 0) - b.point(i, 0));
                double ha = Math.atan2(a.point(i + 1, 1) - a.point(i, 1), a.point(i + 1, 0) - a.point(i, 0));
                double tx = Math.cos(hb);
                double ty = Math.sin(hb);
                double ux = (b.point(i, 0) + b.point(i + 1, 0) - a.point(i, 0) - a.point(i + 1, 0)) / 2;
                double uy = (b.point(i, 1) + b.point(i + 1, 1) - a.point(i, 1) - a.point(i + 1, 1)) / 2;
                double ut = ux * tx + uy * ty;
                double gx = l * (ut * tx + cn * (ux - ut * tx));
                double gy = l * (ut * ty + cn * (uy - ut * ty));
                double rx = (b.point(i, 0) + b.point(i + 1, 0)) / 2 - c[0];
                double ry = (b.point(i, 1) + b.point(i + 1, 1)) / 2 - c[1];
                fx += gx;
                fy += gy;
                torque += rx * gy - ry * gx + cn * l * l * l / 12 * Math.IEEEremainder(hb - ha, 2 * Math.PI);
                scale += cn * l * Math.hypot(ux, uy);
            }
            assertTrue(Math.hypot(fx, fy) <= 1e-8 * scale, "frame " + k + ": net force " + Math.hypot(fx, fy));
            assertTrue(Math.abs(torque) <= 1e-8 * scale * body.lengthUm(), "frame " + k + ": net torque " + torque);
        }
    }

    /**
     * With the agar's drag, 10 times larger across the body than along it, the body moves against
     * its body wave, as a crawling worm does: in the kymogram's frames 0–180 the wave runs head to
     * tail (each joint's bend follows the bend three joints nearer the head by 12 frames) and the
     * worm crawls head first at a real worm's speed on agar, 100–300 µm/s; in frames 200–320 the
     * wave runs tail to head (a lag of −5 frames) and the worm reverses, faster (100–500 µm/s), as
     * worms do before an omega turn.
     */
    @Test
    void onAgarTheBodyMovesAgainstItsWaveAtARealWormsSpeed() {
        assertEquals(10, PostureMotion.dragAnisotropy(config.environment(), body), 1e-9);
        double forward = forwardSpeed("0:180");
        assertTrue(forward > 100 && forward < 300, "forward speed " + forward + " µm/s");
        double reversal = forwardSpeed("200:320");
        System.out.printf("forward %.0f µm/s, reversal %.0f µm/s%n", forward, reversal);
        assertTrue(reversal < -100 && reversal > -500, "reversal speed " + reversal + " µm/s");
    }

    /** Mean velocity of the centroid toward the head over the frames {@code range}, µm/s. */
    private double forwardSpeed(String range) {
        List<BodyState> st = PostureMotion.states(kymogram.select(FrameRange.parse(range), "frames"), body, 1, 32, 10);
        double forward = 0;
        for (int k = 1; k < st.size(); k++) {
            BodyState a = st.get(k - 1);
            double[] ca = centroid(a);
            double[] cb = centroid(st.get(k));
            double hx = a.point(0, 0) - ca[0];
            double hy = a.point(0, 1) - ca[1];
            forward += ((cb[0] - ca[0]) * hx + (cb[1] - ca[1]) * hy) / Math.hypot(hx, hy);
        }
        return forward / st.get(st.size() - 1).timeS();
    }

    @Test
    void theGainScalesEveryAngleAndTheStatesCarryThem() {
        Kymogram turn = kymogram.select(FrameRange.parse("340:342"), "frames");
        List<BodyState> st = PostureMotion.states(turn, body, 1.5, 32, 10);
        double[] a = kymogram.angles(341);
        for (int j = 0; j < a.length; j++) {
            a[j] *= 1.5;
        }
        double[] want = BendTrack.resample(a, body);
        for (int k = 0; k < want.length; k++) {
            assertEquals(want[k], st.get(1).dvAngle(k), 1e-12);
            double heading = Math.atan2(st.get(1).point(k + 2, 1) - st.get(1).point(k + 1, 1),
                    st.get(1).point(k + 2, 0) - st.get(1).point(k + 1, 0))
                    - Math.atan2(st.get(1).point(k + 1, 1) - st.get(1).point(k, 1),
                            st.get(1).point(k + 1, 0) - st.get(1).point(k, 0));
            assertEquals(want[k], Math.IEEEremainder(heading, 2 * Math.PI), 1e-9, "joint " + k);
        }
        assertEquals(1 / 32.0, st.get(1).timeS(), 1e-12);
    }

    private double[] centroid(BodyState s) {
        double x = 0;
        double y = 0;
        for (int i = 0; i < s.segmentCount(); i++) {
            double l = body.segment(i).lengthUm();
            x += l * (s.point(i, 0) + s.point(i + 1, 0)) / 2 / body.lengthUm();
            y += l * (s.point(i, 1) + s.point(i + 1, 1)) / 2 / body.lengthUm();
        }
        return new double[] {x, y};
    }
}
