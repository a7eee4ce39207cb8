package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.wormsim.base.ImageSize;
import org.wormsim.base.InputException;
import org.wormsim.microscope.Appearance;
import org.wormsim.microscope.Camera;
import org.wormsim.microscope.ClipWriter;
import org.wormsim.microscope.MicroscopeClip;
import org.wormsim.microscope.PostureClip;
import org.wormsim.model.WormConfig;
import org.wormsim.render.GlUnavailableException;
import org.wormsim.render.OffscreenRenderer;
import org.wormsim.video.VideoSink;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim render}: a synthetic microscope clip of the simulated (or posed) worm, with its ground truth. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = {"Render a top-down microscope clip of the simulated worm, or of its body in a kymogram's postures",
            "(dark worm on light agar, blur, noise, uneven light, optional body core and halo, plate drift or a tracking",
            "camera), and beside it the ground-truth skeleton file and WCON of the same frames, in pixels."})
public final class RenderCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", paramLabel = "S", description = "Simulated seconds to render (or --postures).")
    private Double seconds;

    @Option(names = "--postures", paramLabel = "FILE", description = "Instead of simulating, pose the body from a"
            + " kymogram CSV (frame,joint01,…: joint angles in rad, head first), one row a frame (docs/RENDER.md).")
    private Path postures;

    @Option(names = "--posture-gain", defaultValue = "1", paramLabel = "G",
            description = "Scale every posture angle by G, 0 to 4 (default ${DEFAULT-VALUE}).")
    private double postureGain;

    @Option(names = "--posture-frames", paramLabel = "FROM:TO", description = "Only these frames of the postures file.")
    private String postureFrames;

    @Option(names = "--fps", defaultValue = "5", paramLabel = "F", description = "Frames per second (default ${DEFAULT-VALUE}).")
    private double fps;

    @Option(names = "--size", defaultValue = "1024x768", paramLabel = "WxH",
            description = "Image size (default ${DEFAULT-VALUE}).")
    private ImageSize size;

    @Option(names = "--um-per-px", defaultValue = "4", paramLabel = "P", description = "Pixel size, µm (default ${DEFAULT-VALUE}).")
    private double umPerPx;

    @Option(names = "--out", required = true, paramLabel = "CLIP", description = "Video file: .mp4 (H.264), .avi (MJPEG) or .mkv (FFV1).")
    private Path out;

    @Option(names = "--frames-dir", paramLabel = "DIR", description = "Also write every frame as PNG into DIR.")
    private Path framesDir;

    @Option(names = "--drift", description = "Let the plate drift slowly under the camera.")
    private boolean drift;

    @Option(names = "--follow", description = "A tracking microscope: the view follows the worm, which stays centred"
            + " while the plate slides under it.")
    private boolean follow;

    @Option(names = "--worms", defaultValue = "1", paramLabel = "N", description = "Worms on the plate, 1 to 50, each"
            + " simulated on its own, placed at random, crossings included (default ${DEFAULT-VALUE}; docs/RENDER.md).")
    private int worms;

    @CommandLine.Mixin
    private AppearanceOptions look = new AppearanceOptions();

    @Option(names = "--seed", defaultValue = "1", description = "Seed of texture, illumination, noise and drift (default ${DEFAULT-VALUE}).")
    private long seed;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Override
    public Integer call() throws IOException {
        ClipWriter.checkWorms(worms, follow, postures != null);
        VideoSink.checkSupported(out, size.width(), size.height());
        if (drift && follow) {
            throw new CommandLine.ParameterException(spec.commandLine(), "choose either --drift or --follow");
        }
        Appearance appearance = look.appearance();
        WormConfig cfg = model.load();
        PostureClip poses = postures == null ? null : PostureClip.of(postures, postureGain, postureFrames, fps, cfg);
        double length = ClipWriter.checkOptions(seconds, poses, fps, umPerPx, cfg.numerics());
        Camera camera = follow ? Camera.FOLLOW : drift ? Camera.DRIFT : Camera.FIXED;
        var settings = new MicroscopeClip.Settings(length, fps, size.width(), size.height(), umPerPx, camera, seed, appearance);
        String summary;
        PrintWriter err = spec.commandLine().getErr();
        try (ProgressBar simBar = ProgressBar.onTerminal(err, "simulating");
                ProgressBar renderBar = ProgressBar.onTerminal(err, "rendering ")) {
            summary = worms > 1
                    ? ClipWriter.writePlate(cfg, worms, settings, out, framesDir, OffscreenRenderer::open, simBar,
                            renderBar).summary(out)
                    : ClipWriter.write(cfg, poses, settings, out, framesDir, OffscreenRenderer::open, simBar, renderBar)
                            .summary(out);
        } catch (GlUnavailableException e) {
            throw new InputException("render: " + e.getMessage());
        }
        spec.commandLine().getOut().append(summary).flush();
        return 0;
    }
}
