package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import org.wormsim.base.GrayImage;
import org.wormsim.base.Version;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.sim.FrameSampler;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.wcon.Wcon;

/**
 * A synthetic microscope clip with its ground truth ({@code wormsim render}). The simulation is
 * sampled first at the clip's frame rate (or the body states are given, as {@link PostureClip}
 * makes them); the field of view is then centred on the box the worm's
 * path covers, and moves as the {@link Camera} says (fixed, drifting plate, or following the
 * worm); each frame is drawn top down by a {@link TopDownRenderer} opened for the clip, and handed
 * to an encoder thread that applies the optics and writes it, while the render thread draws the
 * next. Beside the clip go the skeleton file and the WCON of the same frames, in the clip's pixel
 * frame, with the pixel size in their provenance. A plate of several worms goes through the same
 * loop ({@link #renderFrames}, {@link PlateClip}).
 */
public final class MicroscopeClip {
    /** Frames allowed in flight between the render and the encoder thread. */
    private static final int IN_FLIGHT = 6;

    /**
     * @param seconds clip length, simulated s &gt; 0
     * @param fps frame rate, frames/s &gt; 0
     * @param width image width, px
     * @param height image height, px
     * @param umPerPx pixel size, µm &gt; 0
     * @param camera how the field of view moves: fixed, drifting plate, or following the worm
     * @param seed seeds texture, illumination, noise and drift
     * @param appearance body core, halo and illumination
     */
    public record Settings(double seconds, double fps, int width, int height, double umPerPx, Camera camera, long seed,
            Appearance appearance) {
        public Settings {
            if (!(seconds > 0) || !(fps > 0) || !(umPerPx > 0) || width < 16 || height < 16) {
                throw new IllegalArgumentException("need seconds, fps, pixel size > 0 and at least 16×16 px");
            }
            if (camera == null || appearance == null) {
                throw new IllegalArgumentException("need a camera and an appearance");
            }
        }

        /** The standard appearance, with a fixed or drifting camera. */
        public Settings(double seconds, double fps, int width, int height, double umPerPx, boolean drift, long seed) {
            this(seconds, fps, width, height, umPerPx, drift ? Camera.DRIFT : Camera.FIXED, seed, Appearance.standard());
        }
    }

    /**
     * @param frames frames written
     * @param okFrames frames whose whole body lies inside the image
     * @param view the field of view at t = 0
     * @param skeleton the ground-truth skeleton file
     * @param wcon the ground-truth WCON file
     * @param renderFps frames rendered (and encoded) per wall-clock second
     */
    public record Result(int frames, long okFrames, TopDownView view, Path skeleton, Path wcon, double renderFps) {
        /** What {@code wormsim render} prints of the clip written to {@code clip}: lines, each ending in a newline. */
        public String summary(Path clip) {
            String s = String.format(Locale.ROOT, "%s: %d frames %dx%d at %.6g µm/px, %d with the whole worm in view;"
                    + " %.1f frames/s%nground truth: %s, %s%n", clip, frames, view.width(), view.height(), view.umPerPx(),
                    okFrames, renderFps, skeleton, wcon);
            return okFrames < frames ? s + "note: the worm leaves the field in " + (frames - okFrames)
                    + " frames (marked touches_border); use a larger --um-per-px or --size" + System.lineSeparator() : s;
        }
    }

    private MicroscopeClip() {
    }

    /** The skeleton file beside {@code clip}: its name without extension + {@code .skeleton.csv}. */
    public static Path skeletonPath(Path clip) {
        return clip.resolveSibling(stem(clip) + SkeletonFile.SUFFIX);
    }

    /**
     * The skeleton file of worm {@code worm} (1 …) of a plate beside {@code clip}: its name without
     * extension + {@code .worm<worm>.skeleton.csv}.
     */
    public static Path skeletonPath(Path clip, int worm) {
        if (worm < 1) {
            throw new IllegalArgumentException("worms count from 1, got " + worm);
        }
        return clip.resolveSibling(stem(clip) + ".worm" + worm + SkeletonFile.SUFFIX);
    }

    /** The WCON file beside {@code clip}: its name without extension + {@code .wcon}. */
    public static Path wconPath(Path clip) {
        return clip.resolveSibling(stem(clip) + ".wcon");
    }

    private static String stem(Path clip) {
        String n = clip.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }

    /**
     * Simulates, renders and writes the clip to {@code sink} and its ground truth beside {@code clip}.
     * The renderer is opened from {@code renderers} once the simulation pass is done; what it throws
     * when it cannot open (no OpenGL, say) passes through unchanged.
     */
    public static Result render(Simulation sim, Body body, Settings s, Path clip, FrameSink sink,
            TopDownRenderer.Factory renderers) throws IOException {
        return render(sim, body, s, clip, sink, renderers, ProgressListener.NONE, ProgressListener.NONE);
    }

    /**
     * As {@link #render(Simulation, Body, Settings, Path, FrameSink, TopDownRenderer.Factory)},
     * reporting the progress of the simulation pass and of the render pass.
     */
    public static Result render(Simulation sim, Body body, Settings s, Path clip, FrameSink sink,
            TopDownRenderer.Factory renderers, ProgressListener simulating, ProgressListener rendering)
            throws IOException {
        int n = FrameSampler.frameCount(s.seconds(), s.fps());
        List<BodyState> states = new ArrayList<>(n);
        new FrameSampler(sim, s.fps(), n, (i, st) -> {
            states.add(st);
            simulating.progress((i + 1) / (double) n);
        }).runToEnd();
        return render(states, Map.of(), body, s, clip, sink, renderers, rendering);
    }

    /**
     * Renders the body states {@code states}, one a frame, as the simulation's are rendered, and
     * writes the ground truth beside {@code clip}; {@code source} adds to the ground truth's
     * provenance (where the states came from).
     */
    public static Result render(List<BodyState> states, Map<String, String> source, Body body, Settings s, Path clip,
            FrameSink sink, TopDownRenderer.Factory renderers, ProgressListener rendering) throws IOException {
        int n = states.size();
        TopDownView base = fieldOfView(states, s);
        List<TopDownView> views = s.camera().views(states, base, s.seed());
        MicroscopeOptics optics = MicroscopeOptics.of(s.appearance(), s.seed());
        GroundTruth truth = new GroundTruth();
        double fps = renderFrames(List.of(states), views, body, s, optics, sink, renderers, rendering, List.of(truth));
        Map<String, String> prov = provenance(s, base, optics);
        prov.putAll(source);
        var series = truth.series(LengthUnit.PX, body.segmentCount() + 1, s.fps(), prov);
        Path skel = skeletonPath(clip);
        Path wcon = wconPath(clip);
        commit(List.of(new Output(skel, p -> SkeletonFile.write(p, series)),
                new Output(wcon, p -> Wcon.write(p, series, Wcon.Head.L))), sink);
        return new Result(n, series.okCount(), base, skel, wcon, fps);
    }

    /** Border margin of the ground truth, px: the body's largest radius and 2 px. */
    static double marginPx(Body body, Settings s) {
        double maxR = body.segments().stream().mapToDouble(g -> g.radiusUm()).max().orElse(0);
        return maxR / s.umPerPx() + 2;
    }

    /**
     * Draws frame k of every worm of {@code worms} (state sequences of one length) through
     * {@code views.get(k)} in one render, adds each worm's frame to its ground truth in
     * {@code truths}, and hands the raw frame to an encoder thread that applies {@code optics} and
     * writes it to {@code sink} (not closed), at most {@value #IN_FLIGHT} frames in flight.
     *
     * @return frames rendered (and encoded) per wall-clock second
     */
    static double renderFrames(List<List<BodyState>> worms, List<TopDownView> views, Body body, Settings s,
            MicroscopeOptics optics, FrameSink sink, TopDownRenderer.Factory renderers, ProgressListener rendering,
            List<GroundTruth> truths) throws IOException {
        int n = worms.get(0).size();
        double margin = marginPx(body, s);
        long start = System.nanoTime();
        ExecutorService encoder = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "wormsim-encoder");
            t.setDaemon(true);
            return t;
        });
        Semaphore slots = new Semaphore(IN_FLIGHT);
        List<Future<?>> pending = new ArrayList<>();
        try (TopDownRenderer gl = renderers.open(body, s.width(), s.height(), s.seed(), s.appearance())) {
            for (int k = 0; k < n; k++) {
                TopDownView v = views.get(k);
                List<BodyState> frame = new ArrayList<>(worms.size());
                for (int w = 0; w < worms.size(); w++) {
                    BodyState st = worms.get(w).get(k);
                    frame.add(st);
                    truths.get(w).addPixels(k, st, v, margin);
                }
                GrayImage raw = frame.size() == 1 ? gl.render(frame.get(0), v) : gl.render(frame, v);
                slots.acquireUninterruptibly();
                int index = k;
                pending.add(encoder.submit(() -> {
                    try {
                        sink.write(index, optics.apply(raw, index));
                        return null;
                    } finally {
                        slots.release();
                    }
                }));
                failFast(pending);
                pending.removeIf(Future::isDone);
                rendering.progress((k + 1) / (double) n);
            }
            for (Future<?> f : pending) {
                join(f);
            }
        } finally {
            encoder.shutdownNow();
            awaitEncoder(encoder);
        }
        return n / ((System.nanoTime() - start) / 1e9);
    }

    /** Writes one ground-truth file. */
    @FunctionalInterface
    interface FileWriter {
        void write(Path file) throws IOException;
    }

    /** A ground-truth file {@code target} and what writes it. */
    record Output(Path target, FileWriter writer) {
        /** The hidden part file it is written to first: {@code .NAME.part}, or {@code .part.NAME} for WCON (keeping its extension). */
        Path part() {
            String name = target.getFileName().toString();
            return target.resolveSibling(name.endsWith(".wcon") ? ".part." + name : "." + name + ".part");
        }
    }

    /**
     * Writes every output to its part file, closes the sink (the clip is then complete), and
     * moves every part into place atomically; parts are removed if anything fails.
     */
    static void commit(List<Output> outputs, FrameSink sink) throws IOException {
        try {
            for (Output o : outputs) {
                o.writer().write(o.part());
            }
            sink.close();
            for (Output o : outputs) {
                Files.move(o.part(), o.target(), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            }
        } finally {
            for (Output o : outputs) {
                Files.deleteIfExists(o.part());
            }
        }
    }

    /** The view centred on the box covered by every skeleton point of the clip. */
    static TopDownView fieldOfView(List<BodyState> states, Settings s) {
        double x0 = Double.MAX_VALUE;
        double y0 = Double.MAX_VALUE;
        double x1 = -Double.MAX_VALUE;
        double y1 = -Double.MAX_VALUE;
        for (BodyState st : states) {
            for (int i = 0; i <= st.segmentCount(); i++) {
                x0 = Math.min(x0, st.point(i, 0));
                x1 = Math.max(x1, st.point(i, 0));
                y0 = Math.min(y0, st.point(i, 1));
                y1 = Math.max(y1, st.point(i, 1));
            }
        }
        return new TopDownView(s.width(), s.height(), s.umPerPx(), (x0 + x1) / 2, (y0 + y1) / 2);
    }

    static Map<String, String> provenance(Settings s, TopDownView v, MicroscopeOptics o) {
        Map<String, String> p = new LinkedHashMap<>();
        p.put("source", "wormsim render " + Version.get());
        p.put("um_per_px", fmt(s.umPerPx()));
        p.put("image_size", s.width() + "x" + s.height());
        p.put("pixel_frame", "x right, y down, pixel centres at integers, origin at the top-left pixel");
        p.put("view_centre_um", fmt(v.centreXUm()) + "," + fmt(v.centreYUm()));
        p.put("drift", String.valueOf(s.camera() == Camera.DRIFT));
        p.put("camera", s.camera().name().toLowerCase(Locale.ROOT));
        p.put("seed", String.valueOf(s.seed()));
        p.put("optics", "blur_sigma_px=" + fmt(o.blurSigmaPx()) + " noise_sigma=" + fmt(o.noiseSigma())
                + " vignette=" + fmt(o.vignette()) + " tilt=" + fmt(o.tilt()));
        Appearance a = s.appearance();
        p.put("appearance", "core_width_fraction=" + fmt(a.coreWidthFraction()) + " core_grey=" + fmt(a.coreGrey())
                + " halo_um=" + fmt(a.haloUm()) + " halo_grey=" + fmt(a.haloGrey()));
        return p;
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.6g", v);
    }

    /**
     * Waits until the encoder thread has finished the frame it is writing (frames still queued are
     * dropped), so that a caller cleaning up after a failure never frees the sink under it.
     */
    private static void awaitEncoder(ExecutorService encoder) {
        try {
            encoder.awaitTermination(1, TimeUnit.MINUTES); // one frame takes milliseconds
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static void failFast(List<Future<?>> pending) throws IOException {
        for (Future<?> f : pending) {
            if (f.isDone()) {
                join(f);
            }
        }
    }

    private static void join(Future<?> f) throws IOException {
        try {
            f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while encoding", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof IOException io) {
                throw io;
            }
            throw new IllegalStateException("encoding failed: " + e.getCause(), e.getCause());
        }
    }
}
