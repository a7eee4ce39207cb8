package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.FrameRange;
import org.wormsim.base.GrayImage;
import org.wormsim.base.Roi;
import org.wormsim.cli.WormsimCommand;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.BodyState;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.planar.PlanarWorm;
import org.wormsim.render.GlAssumptions;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;
import org.wormsim.wcon.WconReader;

class PlateClipTest {
    private static final WormConfig CFG = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR"));
    private static final Supplier<Simulation> WORM = () -> new Simulation(new PlanarWorm(CFG),
            new CpgController(CFG.cpg()), CFG.numerics());
    /** Body width of the default worm, µm. */
    private static final double WIDTH_UM = 2 * CFG.body().segments().stream().mapToDouble(g -> g.radiusUm()).max()
            .orElseThrow();

    private static MicroscopeClip.Settings settings(double seconds, int width, int height, double umPerPx, long seed) {
        return new MicroscopeClip.Settings(seconds, 5, width, height, umPerPx, Camera.FIXED, seed, Appearance.standard());
    }

    /** A renderer drawing plain agar: the ground truth without GL. */
    private static final TopDownRenderer.Factory FLAT = (body, w, h, seed, look) -> new TopDownRenderer() {
        @Override
        public GrayImage render(List<BodyState> states, TopDownView view) {
            byte[] p = new byte[w * h];
            Arrays.fill(p, (byte) 200);
            return GrayImage.of(w, h, p);
        }

        @Override
        public void close() {
        }
    };

    private static final FrameSink DISCARD = new FrameSink() {
        @Override
        public void write(int index, GrayImage frame) {
        }

        @Override
        public void close() {
        }
    };

    private static PlateClip.Result flatPlate(int worms, MicroscopeClip.Settings s, Path clip) throws Exception {
        return PlateClip.render(WORM, worms, CFG.body(), s, clip, DISCARD, FLAT, ProgressListener.NONE,
                ProgressListener.NONE);
    }

    @Test
    void twoWormPlateShowsTwoWormsApartAndOneWhereTheyCross(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        Path clip = dir.resolve("plate.mkv");
        double umPerPx = 8;
        List<SkeletonSeries> truth = PlateClips.render(2, settings(12, 640, 480, umPerPx, 5), clip);
        var wcon = WconReader.readAll(MicroscopeClip.wconPath(clip));
        assertEquals(List.of("1", "2"), wcon.worms().stream().map(WconReader.Worm::id).toList());
        List<GrayImage> frames = new ArrayList<>();
        try (FrameSource src = FrameSource.open(clip, Roi.WHOLE_FRAME, Double.NaN, FrameRange.ALL)) {
            SourceFrame f;
            while ((f = src.next()) != null) {
                frames.add(f.image());
            }
        }
        assertEquals(61, frames.size());
        for (WconReader.Worm w : wcon.worms()) {
            assertEquals(frames.size(), w.series().frames().size(), "worm " + w.id());
        }
        double widthPx = WIDTH_UM / umPerPx;
        int apart = -1;
        int crossing = -1;
        double closest = Double.MAX_VALUE;
        for (int k = 0; k < frames.size(); k++) {
            SkeletonFrame a = truth.get(0).frames().get(k);
            SkeletonFrame b = truth.get(1).frames().get(k);
            if (a.spine() == null || b.spine() == null) {
                continue;
            }
            double d = centreLineDistance(a, b);
            if (apart < 0 && d > 3 * widthPx) {
                apart = k;
            }
            if (d < closest) {
                closest = d;
                crossing = k;
            }
        }
        assertTrue(apart >= 0, "a frame with both worms in view and apart");
        assertTrue(closest < widthPx / 2, "the worms cross in view: closest " + closest + " px at frame " + crossing);
        Files.createDirectories(Path.of("target", "render-test"));
        javax.imageio.ImageIO.write(frames.get(apart).toBufferedImage(), "png",
                Path.of("target", "render-test", "plate-apart.png").toFile());
        javax.imageio.ImageIO.write(frames.get(crossing).toBufferedImage(), "png",
                Path.of("target", "render-test", "plate-crossing.png").toFile());
        int[] labels = new int[2];
        int[] seen = components(frames.get(apart), labels);
        assertEquals(2, labels[0], "two dark worms in frame " + apart);
        int la = labelOn(seen, frames.get(apart).width(), truth.get(0).frames().get(apart));
        int lb = labelOn(seen, frames.get(apart).width(), truth.get(1).frames().get(apart));
        assertTrue(la > 0 && lb > 0 && la != lb, "each truth worm lies on its own dark region: " + la + ", " + lb);
        seen = components(frames.get(crossing), labels);
        assertEquals(1, labels[0], "one dark region where the worms cross, frame " + crossing);
        assertEquals(labelOn(seen, frames.get(crossing).width(), truth.get(0).frames().get(crossing)),
                labelOn(seen, frames.get(crossing).width(), truth.get(1).frames().get(crossing)));
    }

    @Test
    void aRendererReusesItsWormsAndHidesThoseBeyondAFramesStates() throws Exception {
        GlAssumptions.assumeOffscreenGl();
        var s = settings(1, 320, 240, 12, 9);
        List<List<BodyState>> plate = PlateClip.place(PlateClip.simulate(WORM, 3, s, ProgressListener.NONE), CFG.body(), s);
        TopDownView view = new TopDownView(320, 240, 12, 0, 0);
        List<BodyState> three = plate.stream().map(w -> w.get(0)).toList();
        try (TopDownRenderer gl = OffscreenRenderer.open(CFG.body(), 320, 240, 9)) {
            GrayImage alone = gl.render(three.get(0), view);
            int[] count = new int[1];
            components(gl.render(three, view), count);
            int drawn = count[0];
            components(gl.render(List.of(three.get(0)), view), count);
            assertEquals(1, count[0], "one worm drawn after three");
            assertArrayEquals(alone.toArray(), gl.render(three.get(0), view).toArray(), "as it was drawn before the others were made");
            assertTrue(drawn >= 1 && drawn <= 3, drawn + " regions of three worms");
            assertTrue(darkPixels(gl.render(three, view)) > darkPixels(alone), "three worms cover more than one");
        }
    }

    private static long darkPixels(GrayImage f) {
        long n = 0;
        for (byte b : f.toArray()) {
            n += (b & 0xff) < 120 ? 1 : 0;
        }
        return n;
    }

    @Test
    void theSecondWormsPathCrossesTheFirstsInView(@TempDir Path dir) throws Exception {
        for (long seed = 1; seed <= 4; seed++) {
            PlateClip.Result r = flatPlate(2, settings(12, 640, 480, 8, seed), dir.resolve("p" + seed + ".mkv"));
            SkeletonSeries a = SkeletonFile.read(r.skeletons().get(0));
            SkeletonSeries b = SkeletonFile.read(r.skeletons().get(1));
            double widthPx = WIDTH_UM / 8;
            assertTrue(centreLineDistance(a.frames().get(0), b.frames().get(0)) > 2 * widthPx, "seed " + seed
                    + ": apart in frame 0");
            double closest = Double.MAX_VALUE;
            for (int k = 0; k < r.frames(); k++) {
                if (a.frames().get(k).spine() != null && b.frames().get(k).spine() != null) {
                    closest = Math.min(closest, centreLineDistance(a.frames().get(k), b.frames().get(k)));
                }
            }
            assertTrue(closest < widthPx, "seed " + seed + ": centre lines come within " + closest + " px");
        }
    }

    @Test
    void sameSeedGivesTheSameTruthAnotherSeedAnotherPlate(@TempDir Path dir) throws Exception {
        PlateClip.Result a = flatPlate(3, settings(4, 480, 360, 8, 11), dir.resolve("a.mkv"));
        PlateClip.Result b = flatPlate(3, settings(4, 480, 360, 8, 11), dir.resolve("b.mkv"));
        PlateClip.Result c = flatPlate(3, settings(4, 480, 360, 8, 12), dir.resolve("c.mkv"));
        assertEquals(Files.readString(a.wcon()), Files.readString(b.wcon()));
        for (int k = 0; k < 3; k++) {
            assertEquals(Files.readString(a.skeletons().get(k)), Files.readString(b.skeletons().get(k)), "worm " + k);
            assertNotEquals(body(a.skeletons().get(k)), body(c.skeletons().get(k)), "worm " + k);
        }
    }

    @Test
    void thirtyWormsStartWholeInTheFieldAndEachHasItsRecord(@TempDir Path dir) throws Exception {
        long t0 = System.nanoTime();
        PlateClip.Result r = flatPlate(30, settings(20, 1024, 768, 4, 2), dir.resolve("plate.mkv"));
        System.out.printf("30 worms, 20 s at 5 fps: %.1f s simulated and placed (no GL)%n", (System.nanoTime() - t0) / 1e9);
        assertEquals(30, r.worms());
        assertEquals(101, r.frames());
        var wcon = WconReader.readAll(r.wcon());
        assertEquals(30, wcon.worms().size());
        for (int k = 0; k < 30; k++) {
            assertEquals(String.valueOf(k + 1), wcon.worms().get(k).id());
            SkeletonSeries s = SkeletonFile.read(MicroscopeClip.skeletonPath(dir.resolve("plate.mkv"), k + 1));
            assertEquals(101, s.frames().size());
            assertTrue(s.frames().get(0).spine() != null, "worm " + (k + 1) + " whole in view in frame 0");
            assertEquals(s.okCount(), r.okFrames().get(k));
        }
        assertTrue(r.summary(dir.resolve("plate.mkv")).contains("30 worms"), r.summary(dir.resolve("plate.mkv")));
        assertFalse(Files.exists(MicroscopeClip.skeletonPath(dir.resolve("plate.mkv"))), "no single-worm file");
    }

    @Test
    void rigidMotionMovesPointsAndTurnsSegmentsAlike() {
        BodyState s;
        try (Simulation sim = WORM.get()) {
            sim.advanceTo(1.5);
            s = sim.state();
        }
        RigidMotion m = new RigidMotion(2.1, 300, -450);
        BodyState t = m.apply(s);
        for (int i = 0; i < s.segmentCount(); i++) {
            double[] before = axisX(s, i);
            double[] after = axisX(t, i);
            double turned = Math.atan2(after[1], after[0]) - Math.atan2(before[1], before[0]);
            assertEquals(0, Math.IEEEremainder(turned - 2.1, 2 * Math.PI), 1e-9, "segment " + i);
            assertEquals(m.x(s.pose(i, 0), s.pose(i, 1)), t.pose(i, 0), 1e-9);
            assertEquals(s.pose(i, 2), t.pose(i, 2), 0);
        }
        for (int i = 0; i <= s.segmentCount(); i++) {
            assertEquals(m.x(s.point(i, 0), s.point(i, 1)), t.point(i, 0), 1e-9);
            assertEquals(m.y(s.point(i, 0), s.point(i, 1)), t.point(i, 1), 1e-9);
        }
        assertEquals(s.dvAngle(3), t.dvAngle(3), 0);
        assertEquals(s.timeS(), t.timeS(), 0);
    }

    @Test
    void oneWormIsTodaysClip(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        Path cli = dir.resolve("cli.mkv");
        String[] err = new String[1];
        int code = run(err, "render", "--worms", "1", "--seconds", "1", "--fps", "5", "--size", "160x120",
                "--um-per-px", "10", "--out", cli.toString(), "--set", "numerics.engine=PLANAR");
        assertEquals(0, code, err[0]);
        Path direct = dir.resolve("direct.mkv");
        ClipWriter.write(CFG, settings(1, 160, 120, 10, 1), direct, null, OffscreenRenderer::open,
                ProgressListener.NONE, ProgressListener.NONE);
        assertArrayEquals(Files.readAllBytes(direct), Files.readAllBytes(cli), "video");
        assertEquals(Files.readString(MicroscopeClip.skeletonPath(direct)), Files.readString(MicroscopeClip.skeletonPath(cli)));
        assertEquals(Files.readString(MicroscopeClip.wconPath(direct)), Files.readString(MicroscopeClip.wconPath(cli)));
        assertFalse(Files.exists(MicroscopeClip.skeletonPath(cli, 1)));
    }

    @Test
    void plateThroughTheCommandLine(@TempDir Path dir) throws Exception {
        GlAssumptions.assumeOffscreenGl();
        Path clip = dir.resolve("plate.mkv");
        String[] out = new String[2];
        int code = run(out, "render", "--worms", "3", "--seconds", "2", "--fps", "5", "--size", "320x240",
                "--um-per-px", "12", "--drift", "--out", clip.toString(), "--set", "numerics.engine=PLANAR");
        assertEquals(0, code, out[0]);
        assertTrue(out[1].contains("11 frames 320x240") && out[1].contains("3 worms"), out[1]);
        assertEquals(3, WconReader.readAll(MicroscopeClip.wconPath(clip)).worms().size());
        for (int k = 1; k <= 3; k++) {
            assertEquals(11, SkeletonFile.read(MicroscopeClip.skeletonPath(clip, k)).frames().size());
        }
        assertFalse(Files.exists(MicroscopeClip.skeletonPath(clip)));
    }

    @Test
    void badWormCountsAreOneLineAndExitTwo(@TempDir Path dir) throws Exception {
        String[][] bad = {{"--worms", "0"}, {"--worms", "51"}, {"--worms", "2", "--follow"},
            {"--worms", "2", "--postures", dir.resolve("k.csv").toString()}};
        for (String[] b : bad) {
            List<String> args = new ArrayList<>(List.of("render", "--out", dir.resolve("p.mkv").toString()));
            if (!Arrays.asList(b).contains("--postures")) {
                args.addAll(List.of("--seconds", "1"));
            }
            args.addAll(List.of(b));
            String[] err = new String[1];
            assertEquals(2, run(err, args.toArray(String[]::new)), err[0]);
            assertEquals(1, err[0].lines().filter(l -> !l.isBlank()).count(), err[0]);
            assertTrue(err[0].contains("--worms"), err[0]);
            try (Stream<Path> files = Files.list(dir)) {
                assertEquals(0, files.count(), String.join(" ", b) + " wrote nothing");
            }
        }
    }

    /** Runs the command line; {@code out[0]} gets stderr and, if there is room, {@code out[1]} stdout. */
    private static int run(String[] out, String... args) {
        StringWriter o = new StringWriter();
        StringWriter e = new StringWriter();
        var cl = WormsimCommand.commandLine();
        cl.setOut(new PrintWriter(o, true));
        cl.setErr(new PrintWriter(e, true));
        int code = cl.execute(args);
        out[0] = e.toString();
        if (out.length > 1) {
            out[1] = o.toString();
        }
        return code;
    }

    /** The skeleton file without its header (provenance names the seed). */
    private static String body(Path skeleton) throws Exception {
        return String.join("\n", Files.readAllLines(skeleton).stream().filter(l -> !l.startsWith("#")).toList());
    }

    /** Segment x axis of segment {@code i} in the world: its quaternion applied to (1, 0, 0). */
    private static double[] axisX(BodyState s, int i) {
        double w = s.pose(i, 3);
        double x = s.pose(i, 4);
        double y = s.pose(i, 5);
        double z = s.pose(i, 6);
        return new double[] {1 - 2 * (y * y + z * z), 2 * (x * y + w * z)};
    }

    /** Least distance between two centre lines (each point to the other's polyline), px. */
    static double centreLineDistance(SkeletonFrame a, SkeletonFrame b) {
        return Math.min(pointsToLine(a, b), pointsToLine(b, a));
    }

    private static double pointsToLine(SkeletonFrame a, SkeletonFrame b) {
        double best = Double.MAX_VALUE;
        for (int i = 0; i < a.spine().size(); i++) {
            double px = a.spine().x(i);
            double py = a.spine().y(i);
            for (int j = 0; j + 1 < b.spine().size(); j++) {
                double x0 = b.spine().x(j);
                double y0 = b.spine().y(j);
                double dx = b.spine().x(j + 1) - x0;
                double dy = b.spine().y(j + 1) - y0;
                double u = Math.max(0, Math.min(1, ((px - x0) * dx + (py - y0) * dy) / (dx * dx + dy * dy)));
                best = Math.min(best, Math.hypot(px - x0 - u * dx, py - y0 - u * dy));
            }
        }
        return best;
    }

    /**
     * 8-connected regions darker than 120 of at least 200 px (a worm here is over 1000): a label
     * per pixel (0 for none); {@code count[0]} gets the number of such regions.
     */
    private static int[] components(GrayImage f, int[] count) {
        int w = f.width();
        int h = f.height();
        int[] label = new int[w * h];
        int next = 0;
        for (int i = 0; i < w * h; i++) {
            if (label[i] != 0 || f.get(i % w, i / w) >= 120) {
                continue;
            }
            int id = ++next;
            List<Integer> members = new ArrayList<>();
            ArrayDeque<Integer> q = new ArrayDeque<>(List.of(i));
            label[i] = id;
            while (!q.isEmpty()) {
                int p = q.poll();
                members.add(p);
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int x = p % w + dx;
                        int y = p / w + dy;
                        if (x >= 0 && y >= 0 && x < w && y < h && label[y * w + x] == 0 && f.get(x, y) < 120) {
                            label[y * w + x] = id;
                            q.add(y * w + x);
                        }
                    }
                }
            }
            if (members.size() < 200) {
                for (int p : members) {
                    label[p] = -1;
                }
            }
        }
        count[0] = (int) Arrays.stream(label).filter(l -> l > 0).distinct().count();
        return label;
    }

    /** The region label under most of a truth frame's inner skeleton points (0 or less: none). */
    private static int labelOn(int[] label, int width, SkeletonFrame t) {
        int[] votes = new int[Arrays.stream(label).max().orElse(0) + 1];
        for (int i = 3; i < t.spine().size() - 3; i++) {
            int l = label[(int) Math.round(t.spine().y(i)) * width + (int) Math.round(t.spine().x(i))];
            if (l > 0) {
                votes[l]++;
            }
        }
        int best = 0;
        for (int l = 1; l < votes.length; l++) {
            if (votes[l] > votes[best]) {
                best = l;
            }
        }
        return votes[best] > 0 ? best : 0;
    }
}
