package org.wormsim.microscope;

import org.wormsim.io.Kymogram;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.BodyState;
import org.wormsim.model.WormConfig;
import org.wormsim.render.GlAssumptions;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.sim.ProgressListener;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Short rendered clips of a real worm's omega turn, and of the same turn deepened into a delta
 * turn, with their ground truth, for the tests of the analyzer's pose fit: the default body posed
 * by the Broekmans kymogram (data/broekmans-omega-turn/kymogram_omega-turn.csv, 32 frames/s),
 * frames {@value #FIRST_FRAME}–{@value #LAST_FRAME}, through {@code wormsim render --postures}'s
 * code ({@link PostureClip}, {@link ClipWriter}) with a fixed camera and H.264.
 *
 * <p>{@link Turn#OMEGA} plays the turn as measured (gain 1): the body closes on itself, its ends
 * coming within 40 µm of each other, half a body width, around frame 360; the real worm's head
 * also slides over its own body there, so its centre line crosses itself in some frames (28 of
 * 80; video frames 348 and 360 show the overlap). {@link Turn#DELTA} scales every angle by
 * {@value #DELTA_GAIN}: the head crosses over the body at frame 340 and the loop this closes runs
 * down the body to the tail, the centre line crossing itself in every frame from 340 to 383, while
 * the ends stay over 200 µm apart (at gains from 1.1 up, a single loop crosses throughout).
 *
 * <p>The image is sized to the turn: the box the body's centre line covers over the clip plus two
 * body widths on each side, at least {@value #MIN_WIDTH_PX}×{@value #MIN_HEIGHT_PX} px, so a clip
 * is small (at 25 px wide about 340×290) and renders in a few seconds.
 */
public final class TurnClips {
    /** Kymogram frames played: 80 frames, 2.5 s, around the turn (frames 340–380). */
    public static final int FIRST_FRAME = 320;
    public static final int LAST_FRAME = 399;
    /** The kymogram's frame rate, frames/s. */
    public static final double FPS = 32;
    /** The gain at which the measured turn becomes a delta turn. */
    public static final double DELTA_GAIN = 1.4;
    /** The default body's width, µm: twice its largest segment radius. */
    public static final double BODY_WIDTH_UM = 80;
    /** Smallest image, px: enough agar around a 5 px worm for the analyzer's background. */
    public static final int MIN_WIDTH_PX = 160;
    public static final int MIN_HEIGHT_PX = 120;
    static final Path KYMOGRAM = Path.of("data/broekmans-omega-turn/kymogram_omega-turn.csv");

    /** Which turn. */
    public enum Turn {
        OMEGA(1), DELTA(DELTA_GAIN);

        private final double gain;

        Turn(double gain) {
            this.gain = gain;
        }

        /** The factor on the kymogram's angles. */
        public double gain() {
            return gain;
        }
    }

    /** How the worm and the field look. */
    public enum Look {
        /** {@code render}'s defaults: a uniformly dark worm, mildly uneven light. */
        STANDARD(Appearance.standard()),
        /** A light core 60 % of the body's width inside a dark rim. */
        LIGHT_CORE(new Appearance(0.6, 0.75, 0, 0.92, 0.18, 0.10)),
        /** A light halo a fifth of a body width (16 µm) around the body. */
        HALO(new Appearance(0, 0.75, 16, 0.92, 0.18, 0.10)),
        /** Strongly uneven light: 35 % darker corners, 30 % from side to side. */
        UNEVEN_LIGHT(new Appearance(0, 0.75, 0, 0.92, 0.35, 0.30));

        private final Appearance appearance;

        Look(Appearance appearance) {
            this.appearance = appearance;
        }

        public Appearance appearance() {
            return appearance;
        }
    }

    /**
     * A rendered clip.
     *
     * @param video the H.264 clip
     * @param skeleton its ground truth, 26 points a frame in pixels (frame k is kymogram frame {@value #FIRST_FRAME} + k)
     * @param turn which turn
     * @param bodyWidthPx the body's width in the image, px
     * @param umPerPx the pixel size, µm
     */
    public record Clip(Path video, Path skeleton, Turn turn, double bodyWidthPx, double umPerPx) {
        /** The ground truth, read back. */
        public SkeletonSeries truth() {
            return SkeletonFile.read(skeleton);
        }
    }

    private TurnClips() {
    }

    /**
     * Renders {@code turn} with the body {@code bodyWidthPx} wide, looking as {@code look} says,
     * into {@code dir} (as {@code TURN-WIDTHpx-LOOK.mp4} and its skeleton file). Skips the test
     * (fails it in CI) when there is no offscreen OpenGL.
     *
     * @param bodyWidthPx 5 to 25
     */
    public static Clip render(Path dir, Turn turn, double bodyWidthPx, Look look) throws IOException {
        if (!(bodyWidthPx >= 5 && bodyWidthPx <= 25)) {
            throw new IllegalArgumentException("body width must be 5 to 25 px, got " + bodyWidthPx);
        }
        GlAssumptions.assumeOffscreenGl();
        WormConfig cfg = ModelConfigs.defaults();
        double umPerPx = BODY_WIDTH_UM / bodyWidthPx;
        PostureClip poses = PostureClip.of(KYMOGRAM, turn.gain(), FIRST_FRAME + ":" + LAST_FRAME, FPS, cfg);
        double[] box = box(poses);
        int margin = (int) Math.ceil(2 * bodyWidthPx);
        int w = Math.max(MIN_WIDTH_PX, even((box[2] - box[0]) / umPerPx + 2 * margin));
        int h = Math.max(MIN_HEIGHT_PX, even((box[3] - box[1]) / umPerPx + 2 * margin));
        var settings = new MicroscopeClip.Settings(poses.seconds(FPS), FPS, w, h, umPerPx, Camera.FIXED,
                17 + turn.ordinal(), look.appearance());
        Files.createDirectories(dir);
        String name = (turn + "-" + java.math.BigDecimal.valueOf(bodyWidthPx).stripTrailingZeros().toPlainString() + "px-" + look)
                .toLowerCase(Locale.ROOT);
        Path video = dir.resolve(name + ".mp4");
        MicroscopeClip.Result r = ClipWriter.write(cfg, poses, settings, video, null, OffscreenRenderer::open,
                ProgressListener.NONE, ProgressListener.NONE);
        return new Clip(video, r.skeleton(), turn, bodyWidthPx, umPerPx);
    }

    /** x0, y0, x1, y1 of every skeleton point of the clip, µm. */
    private static double[] box(PostureClip poses) {
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (BodyState s : poses.states()) {
            for (int i = 0; i <= s.segmentCount(); i++) {
                b[0] = Math.min(b[0], s.point(i, 0));
                b[1] = Math.min(b[1], s.point(i, 1));
                b[2] = Math.max(b[2], s.point(i, 0));
                b[3] = Math.max(b[3], s.point(i, 1));
            }
        }
        return b;
    }

    private static int even(double px) {
        int n = (int) Math.ceil(px);
        return n + (n & 1);
    }
}
