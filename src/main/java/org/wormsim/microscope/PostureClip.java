package org.wormsim.microscope;

import org.wormsim.io.Kymogram;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.base.FrameRange;
import org.wormsim.base.InputException;
import org.wormsim.model.BodyState;
import org.wormsim.model.WormConfig;

/**
 * The frames of {@code wormsim render --postures}: a kymogram's rows ({@link Kymogram}), those
 * {@code --posture-frames} selects, scaled by {@code --posture-gain} and played by the configured
 * body on the configured medium ({@link PostureMotion}), one row a clip frame at the clip's frame
 * rate. Everything is read and checked when it is built, before any output is opened.
 *
 * @param states the body state of every frame, frame k at k / fps
 * @param provenance what the ground truth records of where its frames came from
 */
public record PostureClip(List<BodyState> states, Map<String, String> provenance) {
    public PostureClip {
        states = List.copyOf(states);
        provenance = Collections.unmodifiableMap(new LinkedHashMap<>(provenance));
    }

    /**
     * Reads {@code file} and poses {@code config}'s body.
     *
     * @param frames {@code from:to} by the file's frame numbers, or null for all
     * @throws InputException naming the file, line and column of a bad row, or the option out of range
     */
    public static PostureClip of(Path file, double gain, String frames, double fps, WormConfig config) {
        if (!(gain >= 0 && gain <= PostureMotion.MAX_GAIN)) {
            throw new InputException("--posture-gain: must be >= 0 and <= " + (int) PostureMotion.MAX_GAIN
                    + " (a factor on every joint angle), got " + gain);
        }
        FrameRange range;
        try {
            range = frames == null ? FrameRange.ALL : FrameRange.parse(frames);
        } catch (IllegalArgumentException e) {
            throw new InputException("--posture-frames: " + e.getMessage());
        }
        ClipWriter.checkFrameRate(fps, config.numerics());
        Kymogram k = Kymogram.read(file, ClipWriter.MAX_FRAMES).select(range, "--posture-frames");
        double anisotropy = PostureMotion.dragAnisotropy(config.environment(), config.body());
        List<BodyState> states = PostureMotion.states(k, config.body(), gain, fps, anisotropy);
        Map<String, String> p = new LinkedHashMap<>();
        p.put("postures", file.toString());
        p.put("posture_frames", k.firstFrame() + ":" + (k.firstFrame() + k.frameCount() - 1));
        p.put("posture_gain", String.format(Locale.ROOT, "%.6g", gain));
        p.put("posture_motion", String.format(Locale.ROOT, "zero net drag force and torque, drag anisotropy %.6g", anisotropy));
        return new PostureClip(states, p);
    }

    /** Number of frames. */
    public int frames() {
        return states.size();
    }

    /** The clip's length at {@code fps}, from its first frame to its last, s. */
    public double seconds(double fps) {
        return (states.size() - 1) / fps;
    }
}
