package org.wormsim.features;

import java.util.Arrays;
import java.util.Locale;

/**
 * The motion state of every frame, after the thresholds of Yemini et al. 2013 (Nat. Methods 10,
 * 877, "motion states"): a frame is a candidate for {@code forward} when the centroid's forward
 * velocity is at least 5 % of the body length per second, {@code backward} when it is at most
 * −5 %, and {@code paused} when its speed is below 2.5 %; where the head is not known (centroid-only
 * data) a speed of at least 5 % is {@code moving}, direction unknown. A run of consecutive frames
 * with one candidate state takes that state when it lasts at least {@value #MIN_DURATION_S} s
 * (first to last frame plus one median frame interval); every other frame is undecided (null).
 * Pure computation.
 */
public final class Motion {
    /** Shortest run that counts as a state, s. */
    static final double MIN_DURATION_S = 0.5;
    /** Moving at or above this fraction of the body length per second. */
    static final double MOVING = 0.05;
    /** Paused below this fraction of the body length per second. */
    static final double PAUSED = 0.025;

    /** A frame's motion state. */
    public enum State {
        FORWARD, BACKWARD, PAUSED,
        /** Moving, direction unknown (no head). */
        MOVING;

        public String token() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /**
     * The states and the pause episodes.
     *
     * @param states per frame, null where undecided
     * @param pauses number of runs of paused frames
     */
    public record Result(State[] states, int pauses) {
        public Result {
            states = states.clone();
        }

        @Override
        public State[] states() {
            return states.clone();
        }

        /** Fraction of the frames with a speed that are in state {@code s}; NaN without any. */
        public double fraction(State s, double[] speed) {
            int n = 0;
            int k = 0;
            for (int i = 0; i < states.length; i++) {
                if (Double.isFinite(speed[i])) {
                    n++;
                    k += states[i] == s ? 1 : 0;
                }
            }
            return n == 0 ? Double.NaN : k / (double) n;
        }
    }

    private Motion() {
    }

    /**
     * @param t frame times, s
     * @param speed centroid speed per frame, NaN where unknown
     * @param forward forward velocity per frame (NaN where unknown, or all NaN without a head)
     * @param length the body length, same unit as the speeds
     * @param headKnown whether forward and backward can be told apart
     */
    public static Result of(double[] t, double[] speed, double[] forward, double length, boolean headKnown) {
        int n = t.length;
        State[] cand = new State[n];
        for (int i = 0; i < n; i++) {
            double v = speed[i];
            if (!Double.isFinite(v)) {
                continue;
            }
            if (v < PAUSED * length) {
                cand[i] = State.PAUSED;
            } else if (!headKnown) {
                cand[i] = v >= MOVING * length ? State.MOVING : null;
            } else if (forward[i] >= MOVING * length) {
                cand[i] = State.FORWARD;
            } else if (forward[i] <= -MOVING * length) {
                cand[i] = State.BACKWARD;
            }
        }
        double dt = medianStep(t);
        State[] out = new State[n];
        int pauses = 0;
        for (int a = 0; a < n;) {
            int b = a;
            while (b + 1 < n && cand[a] != null && cand[b + 1] == cand[a]) {
                b++;
            }
            if (cand[a] != null && t[b] - t[a] + dt >= MIN_DURATION_S - 1e-9) {
                Arrays.fill(out, a, b + 1, cand[a]);
                pauses += cand[a] == State.PAUSED ? 1 : 0;
            }
            a = b + 1;
        }
        return new Result(out, pauses);
    }

    private static double medianStep(double[] t) {
        if (t.length < 2) {
            return 0;
        }
        double[] d = new double[t.length - 1];
        for (int i = 1; i < t.length; i++) {
            d[i - 1] = t[i] - t[i - 1];
        }
        Arrays.sort(d);
        return d[d.length / 2];
    }
}
