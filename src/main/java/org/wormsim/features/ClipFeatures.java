package org.wormsim.features;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;

/**
 * Features of one clip: every frame's features, summary statistics of each per-frame feature,
 * and the clip-level features (docs/FEATURES.md). Lengths are in {@link #unit()}; the
 * {@code …Um…} accessors are in pixels when the unit is px.
 */
public final class ClipFeatures {
    private final LengthUnit unit;
    private final int joints;
    private final List<FrameFeatures> frames;
    private final List<String> columns;
    private final Map<String, Stats> stats;
    private final BodyWave.Result wave;
    private final double distance;
    private final double netDisplacement;
    private final double duration;
    private final double[] jointPositions;
    private final List<Motion> motion;
    private final List<MotionEvent> events;
    private final Map<String, String> notComputable;
    private final MotionSource motionSource;

    ClipFeatures(LengthUnit unit, int joints, List<FrameFeatures> frames, BodyWave.Result wave, double distance,
            double netDisplacement, double duration, double[] jointPositions, Motion[] motion, List<MotionEvent> events,
            Map<String, String> notComputable, MotionSource motionSource) {
        this.motionSource = motionSource;
        this.jointPositions = jointPositions.clone();
        this.motion = List.of(motion);
        this.events = List.copyOf(events);
        this.notComputable = Collections.unmodifiableMap(new LinkedHashMap<>(notComputable));
        this.unit = unit;
        this.joints = joints;
        this.frames = List.copyOf(frames);
        this.columns = List.copyOf(FrameFeatures.columnNames(unit.token(), joints));
        this.wave = wave;
        this.distance = distance;
        this.netDisplacement = netDisplacement;
        this.duration = duration;
        Map<String, Stats> m = new LinkedHashMap<>();
        double[][] byColumn = new double[columns.size()][frames.size()];
        for (int i = 0; i < frames.size(); i++) {
            double[] v = frames.get(i).values();
            for (int c = 0; c < v.length; c++) {
                byColumn[c][i] = v[c];
            }
        }
        for (int c = 0; c < columns.size(); c++) {
            m.put(columns.get(c), Stats.of(byColumn[c]));
        }
        this.stats = Collections.unmodifiableMap(m);
    }

    /**
     * This clip with another body wave and duration (the forward stretches' weighted wave,
     * {@link FeatureExtractor#forwardStretches}).
     */
    ClipFeatures withWave(BodyWave.Result w, double durationS) {
        return new ClipFeatures(unit, joints, frames, w, distance, netDisplacement, durationS, jointPositions,
                motion.toArray(Motion[]::new), events, notComputable, motionSource);
    }

    /** What the motion states were read from. */
    public MotionSource motionSource() {
        return motionSource;
    }

    public LengthUnit unit() {
        return unit;
    }

    /** Number of joints (interior points), N−1. */
    public int jointCount() {
        return joints;
    }

    public List<FrameFeatures> frames() {
        return frames;
    }

    /** Names of the per-frame feature columns, in the order of {@link FrameFeatures#values()}. */
    public List<String> columnNames() {
        return columns;
    }

    /** Summary statistics of every per-frame feature, by column name, in column order. */
    public Map<String, Stats> stats() {
        return stats;
    }

    /** Statistics of column {@code name}; throws when there is no such column. */
    public Stats stats(String name) {
        Stats s = stats.get(name);
        if (s == null) {
            throw new IllegalArgumentException("no feature column '" + name + "' (known: " + columns + ")");
        }
        return s;
    }

    /** Statistics of column number {@code c} of {@link #columnNames()}. */
    public Stats stats(int c) {
        return stats.get(columns.get(c));
    }

    /** Mean signed centroid velocity along the head direction (&gt; 0 forward), µm/s. */
    public double meanForwardSpeedUmPerS() {
        return stats(5).mean();
    }

    /** Mean centroid speed |v|, µm/s. */
    public double meanSpeedUmPerS() {
        return stats(4).mean();
    }

    /** Mean amplitude, % of body length. */
    public double amplitudePercent() {
        return stats(6).mean();
    }

    /** Mean body length, µm. */
    public double meanLengthUm() {
        return stats(7).mean();
    }

    /** Mean |bend angle| at joint {@code joint} (1 … N−1), rad. */
    public double meanAbsBendRad(int joint) {
        return bendStats(joint).meanAbs();
    }

    /** Mean over joints {@code from} … {@code to} (1-based, inclusive) of the mean |bend|, rad. */
    public double meanAbsBendRad(int from, int to) {
        double s = 0;
        for (int j = from; j <= to; j++) {
            s += meanAbsBendRad(j);
        }
        return s / (to - from + 1);
    }

    /** Statistics of the bend at joint {@code joint} (1 … N−1). */
    public Stats bendStats(int joint) {
        checkJoint(joint);
        return stats(FrameFeatures.SCALARS + joint - 1);
    }

    /** Statistics of the angular velocity at joint {@code joint} (1 … N−1). */
    public Stats angularVelocityStats(int joint) {
        checkJoint(joint);
        return stats(FrameFeatures.SCALARS + joints + joint - 1);
    }

    /** Dominant body-wave frequency, Hz; NaN when the clip is too short. */
    public double frequencyHz() {
        return wave.frequencyHz();
    }

    /** Body-wave wavelength along the body, in body lengths; NaN when unknown. */
    public double wavelengthBodyLengths() {
        return wave.wavelengthBodyLengths();
    }

    /** +1 when the body wave runs head → tail (forward crawling), −1 tail → head, 0 unknown. */
    public int waveDirection() {
        return wave.direction();
    }

    /** Fraction 0 … 1 of mid-body bend variance explained by the fitted wave: its quality. */
    public double waveFit() {
        return wave.fit();
    }

    /** Path length of the centroid, summed over consecutive frames that both have a skeleton, µm. */
    public double distanceTravelledUm() {
        return distance;
    }

    /** Straight-line distance from the first to the last centroid, µm. */
    public double netDisplacementUm() {
        return netDisplacement;
    }

    /** Time from the first to the last frame with a skeleton, s. */
    public double durationS() {
        return duration;
    }

    /**
     * Where each joint's bend is centred along the body, as a fraction of its length (mean over
     * frames of (s_{k−1} + 2 s_k + s_{k+1}) / 4, s the points' arc positions): lets joints of
     * different segmentations be compared.
     */
    public double[] jointPositions() {
        return jointPositions.clone();
    }

    /** The motion state of every frame, in frame order (docs/FEATURES.md, "Motion states"). */
    public List<Motion> motion() {
        return motion;
    }

    /** The clip's motion events in time order: stretches of one state (unknown stretches left out). */
    public List<MotionEvent> events() {
        return events;
    }

    /** Fraction 0 … 1 of the frames in state {@code m}. */
    public double fractionIn(Motion m) {
        return motion.isEmpty() ? Double.NaN : motion.stream().filter(x -> x == m).count() / (double) motion.size();
    }

    /** Number of events of state {@code m}. */
    public int eventCount(Motion m) {
        return (int) events.stream().filter(e -> e.state() == m).count();
    }

    /**
     * Features this clip's data cannot give, with the reason (e.g. everything but the position's
     * for centroid-only data); per-joint features are named {@code bend_jKK_rad} and
     * {@code angvel_jKK_rad_per_s}.
     */
    public Map<String, String> notComputable() {
        return notComputable;
    }

    /** Number of frames with a skeleton (ok or coiled): the clip value {@code ok_frames}. */
    public int lineFrames() {
        return (int) frames.stream().filter(FrameFeatures::hasLine).count();
    }

    /** Number of frames of status {@code status}. */
    public int frames(FrameStatus status) {
        return (int) frames.stream().filter(f -> f.status() == status).count();
    }

    /**
     * The clip-level features by name, in a fixed order: frames, ok_frames (with a skeleton, coiled
     * ones included), duration_s,
     * frequency_hz, wavelength_body_lengths, wave_direction, wave_fit, distance_travelled_&lt;u&gt;,
     * net_displacement_&lt;u&gt;, then per motion state the fraction of frames in it
     * ({@code motion_forward_fraction} …) and the number of its events ({@code motion_forward_events} …,
     * {@code motion_paused_events} counting the pauses); NaN for those {@link #notComputable()} names.
     */
    public Map<String, Double> clipValues() {
        Map<String, Double> m = new LinkedHashMap<>();
        m.put("frames", (double) frames.size());
        m.put("ok_frames", (double) lineFrames());
        m.put("duration_s", duration);
        m.put("frequency_hz", frequencyHz());
        m.put("wavelength_body_lengths", wavelengthBodyLengths());
        m.put("wave_direction", (double) waveDirection());
        m.put("wave_fit", waveFit());
        m.put("distance_travelled_" + unit.token(), distance);
        m.put("net_displacement_" + unit.token(), netDisplacement);
        for (Motion state : Motion.values()) {
            m.put("motion_" + state.token() + "_fraction", fractionIn(state));
        }
        for (Motion state : Motion.values()) {
            if (state != Motion.UNKNOWN) {
                m.put("motion_" + state.token() + "_events", (double) eventCount(state));
            }
        }
        m.replaceAll((k, v) -> notComputable.containsKey(k) ? Double.NaN : v);
        return Collections.unmodifiableMap(m);
    }

    private void checkJoint(int joint) {
        if (joint < 1 || joint > joints) {
            throw new IllegalArgumentException("joint must be 1 … " + joints + ", got " + joint);
        }
    }
}
