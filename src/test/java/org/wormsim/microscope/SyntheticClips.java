package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.GrayImage;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Body;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.planar.PlanarWorm;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.video.VideoSink;

/** Rendered clips of the planar engine's default worm, analysed by the clip pipeline, for the end-to-end tests. */
final class SyntheticClips {
    private SyntheticClips() {
    }

    /** Simulates the default worm from rest and renders it with {@code s} into {@code clip} (H.264 .mp4, MJPEG .avi); returns the truth. */
    static SkeletonSeries render(MicroscopeClip.Settings s, Path clip) throws Exception {
        return render(s, clip, ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR")));
    }

    /** As {@link #render(MicroscopeClip.Settings, Path)}, the worm of {@code cfg} (planar engine, CPG). */
    static SkeletonSeries render(MicroscopeClip.Settings s, Path clip, WormConfig cfg) throws Exception {
        Body body = cfg.body();
        try (Simulation sim = new Simulation(new PlanarWorm(cfg), new CpgController(cfg.cpg()), cfg.numerics());
                VideoSink video = new VideoSink(clip, s.width(), s.height(), s.fps())) {
            MicroscopeClip.render(sim, body, s, clip, new FrameSink() {
                @Override
                public void write(int index, GrayImage frame) throws java.io.IOException {
                    video.write(frame.toArray());
                }

                @Override
                public void close() throws java.io.IOException {
                    video.close();
                }
            }, OffscreenRenderer::open);
        }
        return SkeletonFile.read(MicroscopeClip.skeletonPath(clip));
    }

    /** The clip analysed into {@code out} at the defaults (with frame rate {@code fps} unless NaN) and {@code sets}; its centre lines. */
    /** The analyzer's default settings. */
    static org.wormsim.analyzer.AnalyzerConfig defaults() {
        return ClipPipeline.settings();
    }

    static CentreLineRecording analyze(Path clip, Path out, double fps, String... sets) {
        List<String> all = new ArrayList<>(List.of(sets));
        if (!Double.isNaN(fps)) {
            all.add("input.fps=" + fps);
        }
        return ClipPipeline.analyze(clip, out, ClipPipeline.settings(all.toArray(String[]::new)));
    }
}
