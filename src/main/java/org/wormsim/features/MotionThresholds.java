package org.wormsim.features;

import org.wormsim.base.ConfigException;

/**
 * The thresholds of the motion states (docs/FEATURES.md, "Motion states"). Speeds and distances
 * are in body lengths, so clips in pixels and in µm are judged alike. The defaults are those of the
 * Worm Tracker 2 analysis (Yemini et al., Nature Methods 2013): forward or backward at a midbody
 * speed of at least 5 % of the body length per second, kept for at least 0.5 s and covering at least
 * 5 % of the body length; paused at most 2.5 % per second for at least 0.5 s; interruptions of up to
 * 0.25 s bridged.
 *
 * @param moveBodyLengthsPerS least speed of forward or backward crawling, body lengths/s, &gt; 0
 * @param pauseBodyLengthsPerS greatest speed of a pause, body lengths/s, in (0, move]
 * @param minDistanceBodyLengths least distance a forward or backward event covers, body lengths, ≥ 0
 * @param minEventS least duration of a forward, backward or paused event, s, ≥ 0
 * @param maxGapS longest interruption bridged inside such an event, s, ≥ 0
 * @param velocityWindowS the centroid velocity is taken over this window centred on the frame, s, &gt; 0
 * @param waveWindowS the wave's direction is averaged over this window, s, &gt; 0
 * @param turnEndToEnd a frame whose head-to-tail distance is below this fraction of its length is
 *     a turn, in (0, 1)
 * @param waveAgreement a forward (backward) frame whose wave runs tail → head (head → tail) with a
 *     score beyond this is not called forward (backward), in (0, 1]
 */
public record MotionThresholds(double moveBodyLengthsPerS, double pauseBodyLengthsPerS, double minDistanceBodyLengths,
        double minEventS, double maxGapS, double velocityWindowS, double waveWindowS, double turnEndToEnd,
        double waveAgreement) {
    /** The defaults of docs/FEATURES.md. */
    public static final MotionThresholds DEFAULT = new MotionThresholds(0.05, 0.025, 0.05, 0.5, 0.25, 0.5, 1.0, 0.4, 0.2);

    public MotionThresholds {
        positive("moveBodyLengthsPerS", moveBodyLengthsPerS);
        positive("pauseBodyLengthsPerS", pauseBodyLengthsPerS);
        if (pauseBodyLengthsPerS > moveBodyLengthsPerS) {
            throw new ConfigException("pauseBodyLengthsPerS", "must not exceed moveBodyLengthsPerS (" + moveBodyLengthsPerS + ")");
        }
        nonNegative("minDistanceBodyLengths", minDistanceBodyLengths);
        nonNegative("minEventS", minEventS);
        nonNegative("maxGapS", maxGapS);
        positive("velocityWindowS", velocityWindowS);
        positive("waveWindowS", waveWindowS);
        if (!(turnEndToEnd > 0 && turnEndToEnd < 1)) {
            throw new ConfigException("turnEndToEnd", "must be in (0, 1), got " + turnEndToEnd);
        }
        if (!(waveAgreement > 0 && waveAgreement <= 1)) {
            throw new ConfigException("waveAgreement", "must be in (0, 1], got " + waveAgreement);
        }
    }

    private static void positive(String name, double v) {
        if (!(v > 0) || Double.isInfinite(v)) {
            throw new ConfigException(name, "must be > 0, got " + v);
        }
    }

    private static void nonNegative(String name, double v) {
        if (!(v >= 0) || Double.isInfinite(v)) {
            throw new ConfigException(name, "must be >= 0, got " + v);
        }
    }
}
