package org.wormsim.replay;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.OutputFolder;
import org.wormsim.control.BendTrack;
import org.wormsim.features.Posture;
import org.wormsim.model.LyingPose;
import org.wormsim.model.WormConfig;
import org.wormsim.report.Plots;
import org.wormsim.sim.Engines;
import org.wormsim.sim.ProgressListener;
import org.wormsim.sim.Recording;
import org.wormsim.sim.RunOutput;
import org.wormsim.sim.RunSummary;
import org.wormsim.sim.Simulation;
import org.wormsim.sim.SkeletonRecorder;
import org.wormsim.skeleton.SkeletonFrame;

/**
 * {@code simulate --replay}: a measured worm's postures played through the physics of the
 * configured engine and medium ({@link Simulation#replaying}), recorded at the file's frame rate and
 * written as any run is ({@link RunOutput}, in a transaction). The body starts in the first frame's
 * posture: where the file has positions at its head and direction, scaled by the model's length over
 * the measured one, else with its head at the origin and its first segment along −x. Where the file
 * has a path, the folder also holds {@value #PATH_CSV} and {@value #PATH_PNG}, the real centroid
 * path against the simulated one in body lengths ({@link PathComparison}).
 */
public final class ReplayRun {
    public static final String PATH_CSV = "path.csv";
    public static final String PATH_PNG = "path.png";

    /** What the run recorded, measured and, where the file has a path, how far it went from it (else null). */
    public record Outcome(Recording recording, RunSummary summary, PathComparison path, String text) {
    }

    private ReplayRun() {
    }

    /** Replays {@code in} with {@code config} into {@code out} ({@code force}: replace an earlier run's folder). */
    public static Outcome run(WormConfig config, ReplayInput in, Path out, boolean force, boolean wconZip,
            ProgressListener progress) throws IOException {
        checkFps(config, in);
        try (OutputFolder folder = OutputFolder.begin("--out", out, force, RunOutput.RUN)) {
            Map<String, Object> options = new LinkedHashMap<>();
            options.put("replay", in.file().toString());
            options.put("replayFps", in.fps());
            options.put("replayFirstFrame", in.firstFrame());
            options.put("replayFrames", in.angles().size());
            options.put("replayInterpolatedFrames", in.interpolated());
            options.put("engine", config.numerics().engine().name());
            Measured m = replay(config, in, progress);
            if (m.path() != null) {
                options.put("pathErrorMeanBodyLengths", m.path().meanPlacedL());
                options.put("pathErrorEndBodyLengths", m.path().endPlacedL());
                options.put("pathErrorAlignedMeanBodyLengths", m.path().meanAlignedL());
                options.put("pathErrorAlignedEndBodyLengths", m.path().endAlignedL());
                writePath(folder.dir(), in, m.simPath(), m.path());
            }
            RunOutput.in(folder.dir()).write(config, options, m.recording(), in.fps(), m.summary(), wconZip);
            folder.commit();
            return new Outcome(m.recording(), m.summary(), m.path(), text(in, m.summary(), m.path(), out));
        }
    }

    /**
     * A replay's run and measurements, in memory.
     *
     * @param simPath the simulated centroid per recorded frame, body lengths
     * @param path the comparison with the real path (null when the file has none or nothing was recorded)
     */
    public record Measured(Recording recording, RunSummary summary, List<double[]> simPath, PathComparison path) {
    }

    /** Replays {@code in} with {@code config} without writing anything (what a fit's path target evaluates). */
    public static Measured replay(WormConfig config, ReplayInput in, ProgressListener progress) {
        checkFps(config, in);
        double bodyUm = config.body().lengthUm();
        BendTrack track = new BendTrack(in.angles(), in.fps(), config.body());
        LyingPose start = in.head() == null ? new LyingPose(0, 0, Math.PI, track.frame(0))
                : new LyingPose(in.head()[0] * bodyUm, in.head()[1] * bodyUm, in.firstSegmentRad(), track.frame(0));
        Recording rec;
        try (Simulation sim = Simulation.replaying(Engines.create(config), track, start, config.numerics())) {
            rec = new SkeletonRecorder(in.durationS(), in.fps()).run(sim, progress);
        }
        List<double[]> sim = new ArrayList<>();
        for (SkeletonFrame f : rec.frames()) {
            Posture p = Posture.of(f.spine());
            sim.add(new double[] {p.cx() / bodyUm, p.cy() / bodyUm});
        }
        PathComparison path = in.hasPath() && !sim.isEmpty()
                ? PathComparison.of(in.centroids().subList(0, sim.size()), sim, false) : null;
        return new Measured(rec, RunSummary.of(config, rec, in.fps()), sim, path);
    }

    private static void checkFps(WormConfig config, ReplayInput in) {
        double maxFps = 1.0 / config.numerics().stepS();
        if (in.fps() > maxFps) {
            throw new InputException(in.file() + ": " + in.fps() + " frames/s is more than one frame per physics step ("
                    + maxFps + " frames/s); give a lower --replay-fps or a smaller numerics.stepMs");
        }
    }

    private static String text(ReplayInput in, RunSummary summary, PathComparison path, Path out) {
        StringBuilder b = new StringBuilder(summary.text(out));
        b.append(String.format(Locale.ROOT, "  replay                  %d frames of %s at %s frames/s%s%n", in.angles().size(),
                in.file(), in.fps(), in.interpolated() == 0 ? "" : ", " + in.interpolated() + " without a line interpolated"));
        if (path != null) {
            b.append(String.format(Locale.ROOT, "  path error vs real      mean %.3f L, at the end %.3f L (as placed);"
                    + " %.3f L, %.3f L after the best rigid alignment -> %s%n", path.meanPlacedL(), path.endPlacedL(),
                    path.meanAlignedL(), path.endAlignedL(), PATH_PNG));
        }
        return b.toString();
    }

    private static void writePath(Path dir, ReplayInput in, List<double[]> sim, PathComparison c) throws IOException {
        List<double[]> real = in.centroids().subList(0, sim.size());
        AtomicFile.write(dir.resolve(PATH_CSV), o -> {
            PrintWriter p = new PrintWriter(new java.io.OutputStreamWriter(o, java.nio.charset.StandardCharsets.UTF_8));
            p.println("frame,t_s,real_x_L,real_y_L,sim_x_L,sim_y_L,error_L");
            for (int i = 0; i < real.size(); i++) {
                double[] r = real.get(i);
                double[] s = sim.get(i);
                p.printf(Locale.ROOT, "%d,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f%n", in.firstFrame() + i, i / in.fps(), r[0], r[1],
                        s[0], s[1], Math.hypot(r[0] - s[0], r[1] - s[1]));
            }
            p.flush();
        });
        Plots.lines(String.format(Locale.ROOT, "Centroid path: real and replayed (mean error %.3f L)", c.meanPlacedL()),
                "x, body lengths", "y, body lengths", List.of(series("real", real), series("replayed", sim)), false,
                dir.resolve(PATH_PNG));
    }

    private static Plots.Series series(String name, List<double[]> p) {
        double[] x = new double[p.size()];
        double[] y = new double[p.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = p.get(i)[0];
            y[i] = p.get(i)[1];
        }
        return new Plots.Series(name, x, y);
    }
}
