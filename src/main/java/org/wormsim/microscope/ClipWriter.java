package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Path;
import org.wormsim.base.GrayImage;
import org.wormsim.control.Controller;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.video.VideoSink;

/**
 * A simulated worm filmed through the synthetic microscope into a video file ({@link VideoSink}:
 * its container and codec from the file's extension), and on request every frame as a PNG too,
 * with the ground-truth skeleton and WCON beside the video ({@link MicroscopeClip}). A video whose
 * rendering fails is deleted, not left half-written.
 */
public final class ClipWriter {
    private ClipWriter() {
    }

    /**
     * Renders {@code config}'s worm as {@code settings} say into {@code video} (and PNGs into
     * {@code framesDir} unless it is null), drawing through the renderers {@code renderers} opens.
     */
    public static MicroscopeClip.Result write(WormConfig config, MicroscopeClip.Settings settings, Path video,
            Path framesDir, TopDownRenderer.Factory renderers, ProgressListener simulating, ProgressListener rendering)
            throws IOException {
        try (Simulation sim = new Simulation(Engines.create(config), Controller.of(config, 0), config.numerics())) {
            VideoSink sink = new VideoSink(video, settings.width(), settings.height(), settings.fps());
            try {
                return MicroscopeClip.render(sim, config.body(), settings, video, frames(sink, framesDir), renderers,
                        simulating, rendering);
            } catch (RuntimeException | IOException | Error e) {
                sink.abort();
                throw e;
            }
        }
    }

    private static FrameSink frames(VideoSink video, Path framesDir) throws IOException {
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
        return framesDir == null ? v : FrameSink.both(v, new PngFrames(framesDir));
    }
}
