package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Supplier;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.sim.FrameSampler;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.Wcon;

/**
 * A plate: several simulated worms in one synthetic microscope clip, with each worm's ground truth
 * ({@code wormsim render --worms N}).
 *
 * <ol>
 * <li>Each worm is simulated on its own ({@link #simulate}: one {@link Simulation} each, of the one
 * model, on a pool of threads) after a seeded warm-up of 0 to {@value #MAX_WARMUP_S} s, in whole
 * physics steps, that is dropped: the worms' clocks are offset so that they do not move in
 * lockstep. Frame k is the state after warm-up + k / fps, at time k / fps of the clip.</li>
 * <li>Each worm's states are moved onto the plate by one rigid motion ({@link #place},
 * {@link PlateLayout}): spread over the field with random headings, whole inside the field in
 * frame 0, the second worm aimed across the first's path so that every plate of two or more has
 * a crossing. Worms do not interact: they overlap and cross as real worms crawl over each other.</li>
 * <li>The field of view is centred on the plate (the world origin) and fixed, or drifting with
 * {@link Camera#DRIFT} ({@link Camera#FOLLOW} tracks one worm and is refused). Each frame draws
 * every worm in one render, then goes through the optics and the encoder thread as a single
 * worm's clip does ({@link MicroscopeClip#renderFrames}).</li>
 * <li>Beside the clip go the WCON ({@link MicroscopeClip#wconPath}) with one record a worm, ids
 * "1" … "N", and one skeleton file a worm ({@link MicroscopeClip#skeletonPath(Path, int)}), in
 * the clip's pixels, each frame marked {@code touches_border} unless that worm lies whole inside
 * the field; all are written to part files and moved into place once the clip is complete.</li>
 * </ol>
 */
public final class PlateClip {
    /** Most worms on a plate. */
    public static final int MAX_WORMS = 50;
    /** Longest warm-up dropped before a worm's first frame, s. */
    public static final double MAX_WARMUP_S = 2;
    /** Keeps the warm-ups' random numbers apart from the layout's, texture's and noise's of the same seed. */
    private static final long WARMUP_SALT = 0x7761726d7570L;

    /**
     * @param frames frames written
     * @param view the field of view at t = 0
     * @param okFrames for each worm, frames in which its whole body lies inside the image
     * @param skeletons each worm's ground-truth skeleton file, worm 1 first
     * @param wcon the ground-truth WCON file, all worms
     * @param renderFps frames rendered (and encoded) per wall-clock second
     */
    public record Result(int frames, TopDownView view, List<Long> okFrames, List<Path> skeletons, Path wcon,
            double renderFps) {
        public Result {
            okFrames = List.copyOf(okFrames);
            skeletons = List.copyOf(skeletons);
            if (frames < 1 || okFrames.size() != skeletons.size() || skeletons.isEmpty() || view == null
                    || wcon == null) {
                throw new IllegalArgumentException("a plate has frames, a view, a WCON and one skeleton file a worm");
            }
        }

        /** Worms on the plate. */
        public int worms() {
            return skeletons.size();
        }

        /** What {@code wormsim render --worms N} prints of the clip written to {@code clip}: lines, each ending in a newline. */
        public String summary(Path clip) {
            long ok = okFrames.stream().mapToLong(Long::longValue).sum();
            return String.format(Locale.ROOT, "%s: %d frames %dx%d at %.6g µm/px, %d worms, %d of %d worm-frames with"
                    + " the whole worm in view; %.1f frames/s%nground truth: %s (%d worms), %s … %s%n", clip, frames,
                    view.width(), view.height(), view.umPerPx(), worms(), ok, (long) frames * worms(), renderFps, wcon,
                    worms(), skeletons.get(0), skeletons.get(worms() - 1));
        }
    }

    private PlateClip() {
    }

    /**
     * Simulates, places, renders and writes a plate of {@code worms} worms, each simulated by a
     * simulation {@code newWorm} makes (called once a worm, from pool threads).
     */
    public static Result render(Supplier<Simulation> newWorm, int worms, Body body, MicroscopeClip.Settings s,
            Path clip, FrameSink sink, TopDownRenderer.Factory renderers, ProgressListener simulating,
            ProgressListener rendering) throws IOException {
        List<List<BodyState>> placed = place(simulate(newWorm, worms, s, simulating), body, s);
        return render(placed, Map.of(), body, s, clip, sink, renderers, rendering);
    }

    /**
     * Each worm's states, unplaced: a simulation from {@code newWorm} run through its seeded
     * warm-up and then sampled at the clip's frame rate, the warm-up taken off the times.
     */
    public static List<List<BodyState>> simulate(Supplier<Simulation> newWorm, int worms, MicroscopeClip.Settings s,
            ProgressListener simulating) {
        checkWorms(worms);
        int n = FrameSampler.frameCount(s.seconds(), s.fps());
        SplittableRandom rnd = new SplittableRandom(s.seed() ^ WARMUP_SALT);
        double[] warmup = new double[worms];
        for (int k = 0; k < worms; k++) {
            warmup[k] = MAX_WARMUP_S * rnd.nextDouble();
        }
        int threads = Math.min(worms, Runtime.getRuntime().availableProcessors());
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "wormsim-plate");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<List<BodyState>>> runs = new ArrayList<>();
            for (int k = 0; k < worms; k++) {
                double w = warmup[k];
                runs.add(pool.submit(() -> sampled(newWorm, w, n, s.fps())));
            }
            List<List<BodyState>> out = new ArrayList<>(worms);
            for (Future<List<BodyState>> f : runs) {
                out.add(join(f));
                simulating.progress(out.size() / (double) worms);
            }
            return out;
        } finally {
            pool.shutdownNow();
        }
    }

    private static List<BodyState> sampled(Supplier<Simulation> newWorm, double warmupS, int frames, double fps) {
        RigidMotion still = new RigidMotion(0, 0, 0);
        try (Simulation sim = newWorm.get()) {
            long skip = (long) Math.floor(warmupS / sim.stepS());
            double startS = skip * sim.stepS();
            List<BodyState> out = new ArrayList<>(frames);
            for (int k = 0; k < frames; k++) {
                sim.advanceTo(startS + k / fps);
                out.add(still.apply(sim.state(), (sim.steps() - skip) * sim.stepS()));
            }
            return out;
        }
    }

    /** The worms' states moved onto the plate by the seeded layout ({@link PlateLayout}) for the field {@code s} gives. */
    public static List<List<BodyState>> place(List<List<BodyState>> worms, Body body, MicroscopeClip.Settings s) {
        checkWorms(worms.size());
        List<TopDownView> views = views(worms, s);
        double widthUm = 2 * body.segments().stream().mapToDouble(g -> g.radiusUm()).max().orElse(0);
        var motions = PlateLayout.motions(worms, views, MicroscopeClip.marginPx(body, s), widthUm, s.seed());
        return PlateLayout.place(worms, motions);
    }

    /**
     * Renders placed worms ({@link #place}: one state sequence a worm, all of one length, at the
     * clip's frame times) through the plate's field of view and writes their ground truth beside
     * {@code clip}; {@code source} adds to the ground truth's provenance.
     */
    public static Result render(List<List<BodyState>> placed, Map<String, String> source, Body body,
            MicroscopeClip.Settings s, Path clip, FrameSink sink, TopDownRenderer.Factory renderers,
            ProgressListener rendering) throws IOException {
        checkWorms(placed.size());
        int n = placed.get(0).size();
        if (n == 0 || placed.stream().anyMatch(w -> w.size() != n)) {
            throw new IllegalArgumentException("every worm of a plate needs the same number of frames, at least one");
        }
        List<TopDownView> views = views(placed, s);
        MicroscopeOptics optics = MicroscopeOptics.of(s.appearance(), s.seed());
        List<GroundTruth> truths = new ArrayList<>();
        for (int k = 0; k < placed.size(); k++) {
            truths.add(new GroundTruth());
        }
        double fps = MicroscopeClip.renderFrames(placed, views, body, s, optics, sink, renderers, rendering, truths);
        Map<String, String> prov = MicroscopeClip.provenance(s, views.get(0), optics);
        prov.put("worms", String.valueOf(placed.size()));
        prov.put("layout", "independent worms, warm-up 0-" + (int) MAX_WARMUP_S + " s, spread at random headings,"
                + " worm 2 aimed across worm 1 (seed " + s.seed() + ")");
        prov.putAll(source);
        List<MicroscopeClip.Output> outputs = new ArrayList<>();
        List<Wcon.WormFrames> records = new ArrayList<>();
        List<Path> skeletons = new ArrayList<>();
        List<Long> ok = new ArrayList<>();
        for (int k = 0; k < placed.size(); k++) {
            Map<String, String> own = new LinkedHashMap<>(prov);
            own.put("worm", (k + 1) + " of " + placed.size());
            SkeletonSeries series = truths.get(k).series(LengthUnit.PX, body.segmentCount() + 1, s.fps(), own);
            Path skel = MicroscopeClip.skeletonPath(clip, k + 1);
            outputs.add(new MicroscopeClip.Output(skel, p -> SkeletonFile.write(p, series)));
            records.add(new Wcon.WormFrames(String.valueOf(k + 1), series.frames(), null));
            skeletons.add(skel);
            ok.add(series.okCount());
        }
        Path wcon = MicroscopeClip.wconPath(clip);
        outputs.add(new MicroscopeClip.Output(wcon, p -> Wcon.writeWorms(p, LengthUnit.PX, s.fps(), "table1", prov,
                records, Wcon.Head.L)));
        MicroscopeClip.commit(outputs, sink);
        return new Result(n, views.get(0), ok, skeletons, wcon, fps);
    }

    /** The view of each frame: centred on the plate (the world origin), fixed or drifting. */
    private static List<TopDownView> views(List<List<BodyState>> worms, MicroscopeClip.Settings s) {
        if (s.camera() == Camera.FOLLOW) {
            throw new IllegalArgumentException("a plate's field of view is fixed or drifting; following tracks one worm");
        }
        TopDownView base = new TopDownView(s.width(), s.height(), s.umPerPx(), 0, 0);
        return s.camera().views(worms.get(0), base, s.seed());
    }

    private static void checkWorms(int worms) {
        if (worms < 1 || worms > MAX_WORMS) {
            throw new IllegalArgumentException("a plate holds 1 to " + MAX_WORMS + " worms, got " + worms);
        }
    }

    private static <T> T join(Future<T> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while simulating a plate", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            if (e.getCause() instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException("simulating a worm failed: " + e.getCause(), e.getCause());
        }
    }
}
