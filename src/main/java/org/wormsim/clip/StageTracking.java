package org.wormsim.clip;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.StageMode;
import org.wormsim.analyzer.StageMotion;
import org.wormsim.base.Box;
import org.wormsim.base.CpuClock;
import org.wormsim.base.GrayImage;
import org.wormsim.io.StageLog;

/**
 * The plate position of each decoded frame under {@code analyze --stage-motion off|on|auto}
 * (docs/ANALYZER.md, "Stage motion"). The first decoded frame is at (0, 0); each later one at the
 * previous one's position minus the background's shift between them ({@link StageMotion}; plate =
 * image + stage). Each frame is measured against a reference frame, not the one before, so that the
 * sub-pixel errors of the shifts do not add up frame by frame: the reference is the first frame, and
 * it is renewed on a frame whose shift from it passes an eighth of the image's short side (the
 * overlap stays above 7/8) or whose correlation peak is below {@code minResponse}; such a frame keeps
 * the previous frame's position. In
 * {@code auto} it measures the first {@code autoProbeS} s and then goes on only when the
 * background's net displacement over them was at least {@code autoMinPx} and at least half its path
 * (a tracking camera or a moving plate moves the background one way; shifts of a background with
 * no texture, e.g. masked to black, are noise that wanders to and fro); otherwise, and when the
 * images differ in size, the clip gets no stage positions. A clip with a stage log ({@link StageLog},
 * found beside it) takes its positions from the log instead, relative to the first decoded frame's,
 * unless the mode is off. Use one instance per clip, in frame order.
 */
final class StageTracking implements AutoCloseable {
    private final AnalyzerConfig.Stage settings;
    private StageMotion motion;
    private double refX;
    private double refY;
    private double sx;
    private double sy;
    private double t0 = Double.NaN;
    private double probePathPx;
    private double probeNetPx;
    private int probeFrames;
    private String refused = "";
    private int unreliable;
    private int references = 1;
    private long cpuNs;
    private int frames;
    /** Null while undecided (auto, probing); then whether positions are measured. */
    private Boolean measured;
    private final StageLog log;
    private double[] logOrigin;

    /** The tracking of clip {@code input} under {@code config}: from its stage log when one lies beside it. */
    static StageTracking forClip(Path input, AnalyzerConfig config) {
        Path logFile = ClipOutputs.stageLogOf(input);
        AnalyzerConfig.Input in = config.input();
        StageLog log = Files.isRegularFile(logFile) ? StageLog.read(logFile, in.hasPixelSize() ? in.umPerPx() : Double.NaN)
                : null;
        return new StageTracking(config.stage(), log);
    }

    /** @param log the clip's stage log, or null to measure the stage's motion from the images */
    StageTracking(AnalyzerConfig.Stage settings, StageLog log) {
        this.settings = settings;
        this.log = settings.mode() == StageMode.OFF ? null : log;
        this.measured = this.log != null ? Boolean.TRUE : switch (settings.mode()) {
            case ON -> Boolean.TRUE;
            case OFF -> Boolean.FALSE;
            case AUTO -> null;
        };
    }

    /**
     * The plate position {x, y} of the next decoded frame, number {@code frame}, or null when not
     * measured (any more); {@code wormBoxes} are the frame's worms (null, or null entries, for none), left out
     * of the images compared, with those of the reference frame.
     */
    double[] next(int frame, double timeS, GrayImage image, Box... wormBoxes) {
        Box[] boxes = wormBoxes == null ? new Box[0] : wormBoxes;
        frames++;
        if (Boolean.FALSE.equals(measured)) {
            return null;
        }
        if (log != null) {
            double[] p = log.at(frame, timeS);
            if (logOrigin == null) {
                logOrigin = p;
            }
            return new double[] {p[0] - logOrigin[0], p[1] - logOrigin[1]};
        }
        if (Double.isNaN(t0)) {
            t0 = timeS;
        }
        if (measured == null && timeS - t0 >= settings.autoProbeS()) {
            measured = cameraMoved();
            if (!measured) {
                return null;
            }
        }
        if (motion != null && (motion.width() != image.width() || motion.height() != image.height())) {
            if (settings.mode() == StageMode.ON) {
                throw new org.wormsim.base.InputException("--stage-motion on needs frames of one size; frame at "
                        + timeS + " s differs (use --stage-motion off)");
            }
            measured = false;
            refused = "images differ in size";
            return null;
        }
        long c0 = CpuClock.threadNs();
        measure(image, boxes);
        cpuNs += CpuClock.threadNs() - c0;
        if (measured == null) {
            probeFrames++;
        }
        return new double[] {sx, sy};
    }

    /** Moves the position to {@code image}'s, measured against the reference (which it may renew). */
    private void measure(GrayImage image, Box[] boxes) {
        if (motion == null) {
            motion = new StageMotion(settings.marginPx(), settings.reducedSidePx(), image.width(), image.height());
            motion.reference(image, boxes);
        } else {
            StageMotion.Shift d = motion.from(image, boxes);
            if (d.response() >= settings.minResponse()) {
                double x = refX - d.dx();
                double y = refY - d.dy();
                if (measured == null) {
                    probePathPx += Math.hypot(x - sx, y - sy);
                    probeNetPx = Math.hypot(x, y);
                }
                sx = x;
                sy = y;
            } else {
                unreliable++;
            }
            if (d.response() < settings.minResponse()
                    || Math.hypot(d.dx(), d.dy()) > Math.min(image.width(), image.height()) / 8.0) {
                motion.reference(image, boxes);
                refX = sx;
                refY = sy;
                references++;
            }
        }
    }

    /**
     * CPU time of the stage measurement per frame of the clip, ms, for {@code bench analyze}: its share
     * of the pipeline's cost a frame (auto's probe alone, spread over the clip, when it turned the
     * measurement off); 0 when none was made.
     */
    double cpuMsPerFrame() {
        return frames == 0 ? 0 : cpuNs / 1e6 / frames;
    }

    /** Whether the clip's frames keep their plate positions (in auto: the probe saw the camera move). */
    boolean measured() {
        return measured == null ? refused.isEmpty() && cameraMoved() : measured;
    }

    @Override
    public void close() {
        if (motion != null) {
            motion.close();
        }
    }

    private boolean cameraMoved() {
        return probeNetPx >= settings.autoMinPx() && probeNetPx >= 0.5 * probePathPx;
    }

    /** What was done, for the summary line and the centre-line file; empty when the mode is off. */
    String note() {
        if (settings.mode() == StageMode.OFF) {
            return "";
        }
        if (log != null) {
            return "stage positions from the stage log " + log.file() + " (" + log.rows() + " rows by "
                    + (log.byFrame() ? "frame" : "time") + ")";
        }
        String how = settings.mode() == StageMode.ON ? "on" : !refused.isEmpty() ? "auto: " + refused
                : String.format(Locale.ROOT, "auto: over the first %d frames the background moved %.1f px net, %.1f px"
                        + " along its path", probeFrames, probeNetPx, probePathPx);
        String bad = unreliable == 0 ? "" : String.format(Locale.ROOT, ", %d frame shifts unreliable (peak < %.2f) taken as 0",
                unreliable, settings.minResponse());
        String refs = motion == null || !measured() ? "" : String.format(Locale.ROOT, ", %d reference frames, images reduced %d times",
                references, motion.factor());
        return (measured() ? "stage motion measured (" : "stage motion not measured (") + how + refs + bad + ")";
    }
}
