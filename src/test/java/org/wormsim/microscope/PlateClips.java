package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.GrayImage;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.planar.PlanarWorm;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.video.VideoSink;

/** Rendered plates of the planar engine's default worm, for the multi-worm end-to-end tests. */
final class PlateClips {
    private PlateClips() {
    }

    /**
     * Simulates {@code worms} default worms (planar engine, CPG) and renders them as a plate with
     * {@code s} into {@code clip} (its extension picks the codec); returns each worm's truth in id
     * order, in the clip's pixels. One worm is today's single-worm clip ({@link SyntheticClips#render}).
     */
    static List<SkeletonSeries> render(int worms, MicroscopeClip.Settings s, Path clip) throws Exception {
        WormConfig cfg = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR"));
        if (worms == 1) {
            return List.of(SyntheticClips.render(s, clip, cfg));
        }
        try (VideoSink video = new VideoSink(clip, s.width(), s.height(), s.fps())) {
            PlateClip.render(() -> new Simulation(new PlanarWorm(cfg), new CpgController(cfg.cpg()), cfg.numerics()),
                    worms, cfg.body(), s, clip, new FrameSink() {
                        @Override
                        public void write(int index, GrayImage frame) throws IOException {
                            video.write(frame.toArray());
                        }

                        @Override
                        public void close() throws IOException {
                            video.close();
                        }
                    }, OffscreenRenderer::open, ProgressListener.NONE, ProgressListener.NONE);
        }
        List<SkeletonSeries> out = new ArrayList<>(worms);
        for (int k = 1; k <= worms; k++) {
            out.add(SkeletonFile.read(MicroscopeClip.skeletonPath(clip, k)));
        }
        return out;
    }
}
