package org.wormsim.microscope;

import org.wormsim.base.GrayImage;

import org.wormsim.io.ModelConfigs;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.cli.WormsimCommand;
import org.wormsim.control.CpgController;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.SkeletonFile;
import org.wormsim.model.Body;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.planar.PlanarWorm;

import org.wormsim.render.OffscreenRenderer;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.video.VideoSink;
import picocli.CommandLine;

/** Rendered clips of the planar engine's default worm, analysed by {@code wormsim analyze}, for the end-to-end tests. */
final class SyntheticClips {
    private SyntheticClips() {
    }

    /** Simulates the default worm from rest and renders it with {@code s} into {@code clip} (H.264 .mp4, MJPEG .avi); returns the truth. */
    static SkeletonSeries render(MicroscopeClip.Settings s, Path clip) throws Exception {
        WormConfig cfg = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR"));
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

    /** {@code wormsim analyze CLIP --out DIR [--fps F] [more]} (no --fps when F is NaN); asserts it succeeds and returns the body file. */
    static CentreLineRecording analyze(Path clip, Path out, double fps, String... more) throws Exception {
        List<String> args = new ArrayList<>(List.of("analyze", clip.toString(), "--out", out.toString()));
        if (!Double.isNaN(fps)) {
            args.addAll(List.of("--fps", String.valueOf(fps)));
        }
        args.addAll(List.of(more));
        run(args.toArray(String[]::new));
        String name = clip.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return CentreLineFile.read(out.resolve((dot > 0 ? name.substring(0, dot) : name) + CentreLineFile.SUFFIX));
    }

    /** {@code wormsim tag FOLDER --auto}; asserts it succeeds and returns what it printed. */
    static String tagAuto(Path folder) {
        return run("tag", folder.toString(), "--auto");
    }

    private static String run(String... args) {
        StringWriter err = new StringWriter();
        StringWriter out = new StringWriter();
        CommandLine cl = WormsimCommand.commandLine();
        cl.setErr(new PrintWriter(err, true));
        cl.setOut(new PrintWriter(out, true));
        assertEquals(0, cl.execute(args), String.join(" ", args) + " failed: " + err);
        return out.toString();
    }
}
