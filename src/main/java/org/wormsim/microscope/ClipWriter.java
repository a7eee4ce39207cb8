package org.wormsim.microscope;

import java.io.IOException;
import java.math.BigDecimal;
import java.nio.file.Path;
import java.util.Locale;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.control.Controller;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.FrameSampler;
import org.wormsim.sim.HeadlessRun;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.video.VideoSink;

/**
 * A simulated worm, or a measured worm's postures played by the model's body ({@link PostureClip}),
 * filmed through the synthetic microscope into a video file ({@link VideoSink}:
 * its container and codec from the file's extension), and on request every frame as a PNG too
 * ({@link PngFrames}, a folder written as a transaction), with the ground-truth skeleton and WCON
 * beside the video ({@link MicroscopeClip}). A video or frames folder whose rendering fails is
 * deleted, not left half-written.
 */
public final class ClipWriter {
    /**
     * Most frames a clip may have. Every frame's body state and ground truth (about 4 KB) stay in
     * memory until the clip is written, 400 MB at this count; and as many 1024×768 PNGs fill tens of GB.
     */
    public static final int MAX_FRAMES = 100_000;

    /** Longest clip, simulated seconds: the longest headless run. */
    public static final double MAX_SECONDS = HeadlessRun.MAX_SECONDS;

    private ClipWriter() {
    }

    /**
     * Checks the clip options before anything is simulated: {@code seconds} in (0, {@link #MAX_SECONDS}],
     * {@code fps} in (0, one frame per physics step of {@code numerics}], at most {@link #MAX_FRAMES}
     * frames in all, and a finite pixel size &gt; 0.
     *
     * @throws InputException naming the option, its range and why
     */
    public static void checkOptions(double seconds, double fps, double umPerPx, Numerics numerics) {
        if (!(seconds > 0) || seconds > MAX_SECONDS) {
            throw new InputException("--seconds: must be > 0 and <= " + num(MAX_SECONDS) + " (one day), got " + seconds);
        }
        checkFrameRate(fps, numerics);
        checkPixelSize(umPerPx);
        if (seconds * fps >= MAX_FRAMES) {
            throw new InputException("--seconds " + num(seconds) + " at --fps " + num(fps) + ": would make "
                    + FrameSampler.frameCount(seconds, fps) + " frames, more than the " + MAX_FRAMES
                    + " a clip may have (they are held in memory); render a shorter clip or a lower --fps");
        }
    }

    /**
     * Checks the options of a clip of {@code seconds} simulated, or of {@code postures} when that
     * is not null (exactly one of them is given), as {@link #checkOptions(double, double, double, Numerics)}
     * does; the postures' length is theirs, so only the frame rate and pixel size are checked.
     *
     * @return the clip's length, s
     * @throws InputException naming the option
     */
    public static double checkOptions(Double seconds, PostureClip postures, double fps, double umPerPx,
            Numerics numerics) {
        if ((seconds == null) == (postures == null)) {
            throw new InputException("render: give either --seconds or --postures" + (seconds == null ? "" : ", not both"));
        }
        if (postures == null) {
            checkOptions(seconds, fps, umPerPx, numerics);
            return seconds;
        }
        checkFrameRate(fps, numerics);
        checkPixelSize(umPerPx);
        return postures.seconds(fps);
    }

    /** Checks {@code fps} in (0, one frame per physics step of {@code numerics}]; an {@link InputException} names --fps. */
    public static void checkFrameRate(double fps, Numerics numerics) {
        double maxFps = 1.0 / numerics.stepS();
        if (!(fps > 0) || fps > maxFps) {
            throw new InputException("--fps: must be > 0 and <= " + num(maxFps) + " (one frame per physics step of "
                    + num(numerics.stepMs()) + " ms), got " + fps);
        }
    }

    private static void checkPixelSize(double umPerPx) {
        if (!(umPerPx > 0) || !Double.isFinite(umPerPx)) {
            throw new InputException("--um-per-px: must be a finite number > 0, got " + umPerPx);
        }
    }

    private static String num(double v) {
        return new BigDecimal(String.format(Locale.ROOT, "%.6g", v)).stripTrailingZeros().toPlainString();
    }

    /**
     * Renders {@code config}'s worm as {@code settings} say into {@code video} (and PNGs into
     * {@code framesDir} unless it is null), drawing through the renderers {@code renderers} opens.
     * Both outputs are opened, and so checked to be writable, before the simulation starts.
     */
    public static MicroscopeClip.Result write(WormConfig config, MicroscopeClip.Settings settings, Path video,
            Path framesDir, TopDownRenderer.Factory renderers, ProgressListener simulating, ProgressListener rendering)
            throws IOException {
        return write(config, null, settings, video, framesDir, renderers, simulating, rendering);
    }

    /**
     * As {@link #write(WormConfig, MicroscopeClip.Settings, Path, Path, TopDownRenderer.Factory,
     * ProgressListener, ProgressListener)}, but when {@code postures} is not null its frames are
     * rendered instead of a simulation, one a frame.
     */
    public static MicroscopeClip.Result write(WormConfig config, PostureClip postures, MicroscopeClip.Settings settings,
            Path video, Path framesDir, TopDownRenderer.Factory renderers, ProgressListener simulating,
            ProgressListener rendering) throws IOException {
        checkOptions(postures == null ? settings.seconds() : null, postures, settings.fps(), settings.umPerPx(),
                config.numerics());
        checkFramesDir(video, framesDir);
        PngFrames pngs = framesDir == null ? null : PngFrames.begin(framesDir, settings.fps());
        VideoSink sink = null;
        try (Simulation sim = postures != null ? null
                : new Simulation(Engines.create(config), Controller.of(config, 0), config.numerics())) {
            sink = new VideoSink(video, settings.width(), settings.height(), settings.fps());
            return sim == null
                    ? MicroscopeClip.render(postures.states(), postures.provenance(), config.body(), settings, video,
                            frames(sink, pngs), renderers, rendering)
                    : MicroscopeClip.render(sim, config.body(), settings, video, frames(sink, pngs), renderers,
                            simulating, rendering);
        } catch (RuntimeException | IOException | Error e) {
            abort(sink, pngs);
            throw e;
        }
    }

    /**
     * Checks the plate options before anything is written: {@code worms} in 1 … {@link PlateClip#MAX_WORMS},
     * and more than one only for a simulated clip without a tracking camera.
     *
     * @throws InputException naming the option
     */
    public static void checkWorms(int worms, boolean follow, boolean postures) {
        if (worms < 1 || worms > PlateClip.MAX_WORMS) {
            throw new InputException("--worms: must be 1 to " + PlateClip.MAX_WORMS + ", got " + worms);
        }
        if (worms > 1 && follow) {
            throw new InputException("--worms " + worms + " with --follow: a plate's field of view is fixed"
                    + " (or drifts with --drift); --follow tracks one worm");
        }
        if (worms > 1 && postures) {
            throw new InputException("--worms " + worms + " with --postures: the postures pose one worm; a plate is simulated");
        }
    }

    /**
     * Renders a plate of {@code worms} of {@code config}'s worms (more than one) as {@code settings}
     * say into {@code video} (and PNGs into {@code framesDir} unless it is null), each worm simulated
     * on its own ({@link PlateClip}). Checked as {@link #write} is, and: at most {@link #MAX_FRAMES}
     * worm-frames in all (each held in memory), no tracking camera.
     */
    public static PlateClip.Result writePlate(WormConfig config, int worms, MicroscopeClip.Settings settings,
            Path video, Path framesDir, TopDownRenderer.Factory renderers, ProgressListener simulating,
            ProgressListener rendering) throws IOException {
        checkWorms(worms, settings.camera() == Camera.FOLLOW, false);
        checkOptions(settings.seconds(), settings.fps(), settings.umPerPx(), config.numerics());
        long wormFrames = (long) worms * FrameSampler.frameCount(settings.seconds(), settings.fps());
        if (wormFrames > MAX_FRAMES) {
            throw new InputException("--worms " + worms + ": would make " + wormFrames + " worm-frames, more than the "
                    + MAX_FRAMES + " a clip may hold (they are held in memory); render fewer worms or a shorter clip");
        }
        checkFramesDir(video, framesDir);
        PngFrames pngs = framesDir == null ? null : PngFrames.begin(framesDir, settings.fps());
        VideoSink sink = null;
        try {
            sink = new VideoSink(video, settings.width(), settings.height(), settings.fps());
            return PlateClip.render(() -> new Simulation(Engines.create(config), Controller.of(config, 0),
                    config.numerics()), worms, config.body(), settings, video, frames(sink, pngs), renderers,
                    simulating, rendering);
        } catch (RuntimeException | IOException | Error e) {
            abort(sink, pngs);
            throw e;
        }
    }

    /** Removes what a failed render had begun writing: the video's temporary file and the frames' staging folder. */
    private static void abort(VideoSink sink, PngFrames pngs) {
        if (sink != null) {
            sink.abort();
        }
        if (pngs != null) {
            pngs.abort();
        }
    }

    private static void checkFramesDir(Path video, Path framesDir) {
        if (framesDir != null && video.toAbsolutePath().normalize().startsWith(framesDir.toAbsolutePath().normalize())) {
            throw new InputException("--out " + video + ": lies inside --frames-dir " + framesDir
                    + ", which is replaced whole; write the clip beside it");
        }
    }

    private static FrameSink frames(VideoSink video, PngFrames pngs) {
        FrameSink v = new FrameSink() {
            @Override
            public void write(int index, GrayImage frame) throws IOException {
                video.write(frame.toArray());
            }

            @Override
            public void close() throws IOException {
                video.close();
            }
        };
        return pngs == null ? v : FrameSink.both(v, pngs);
    }
}
