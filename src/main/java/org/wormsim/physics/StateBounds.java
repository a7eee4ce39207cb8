package org.wormsim.physics;

import java.util.Locale;

/**
 * The bounds every engine checks its state against after each step, so that a diverging run stops
 * with a {@link SimulationFailure} naming the time, the part and the reason instead of writing
 * numbers that mean nothing:
 * <ul>
 * <li>every coordinate, velocity and angle finite;</li>
 * <li>no point faster than {@value #MAX_SPEED_M_PER_S} m/s: about 500 times a crawling worm's speed
 * and 10 times the fastest tail flick a 1 mm body could make by bending at the largest muscle
 * torque against its damping; a state beyond it has left the physics of a worm;</li>
 * <li>no point farther from where the worm started than {@value #START_RADIUS_M} m plus the distance
 * that speed allows in the time run;</li>
 * <li>every joint's bend within ±π: beyond it the two segments would pass through each other (the
 * body folds through itself).</li>
 * </ul>
 * Segment lengths are exact by construction in the planar engine; the 3D engine checks its joint
 * gaps itself.
 */
public final class StateBounds {
    static final double MAX_SPEED_M_PER_S = 0.1;
    static final double START_RADIUS_M = 0.01;

    private StateBounds() {
    }

    /**
     * Throws unless segment {@code segment}'s (0-based) centre at (x, y) m moving at (vx, vy) m/s is
     * within bounds at {@code timeS}. The check allocates nothing unless it fails (it runs every step).
     */
    public static void checkSegment(double timeS, int segment, double x, double y, double vx, double vy) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new SimulationFailure(timeS, part(segment) + " position is not finite");
        }
        if (!Double.isFinite(vx) || !Double.isFinite(vy)) {
            throw new SimulationFailure(timeS, part(segment) + " velocity is not finite");
        }
        if (vx * vx + vy * vy > MAX_SPEED_M_PER_S * MAX_SPEED_M_PER_S) {
            throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                    "%s moves at %.3g m/s, beyond the %.1f m/s any worm motion stays under: the state diverged",
                    part(segment), Math.hypot(vx, vy), MAX_SPEED_M_PER_S));
        }
        double reach = START_RADIUS_M + MAX_SPEED_M_PER_S * timeS;
        if (x * x + y * y > reach * reach) {
            throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                    "%s is %.3g m from the start, farther than it could have moved: the state diverged",
                    part(segment), Math.hypot(x, y)));
        }
    }

    private static String part(int segment) {
        return "segment S" + (segment + 1);
    }

    /** Throws unless joint {@code k}'s (0-based) bend and bend rate are finite and the bend within ±π. */
    public static void checkBend(double timeS, int k, String axis, double bendRad, double rateRadPerS) {
        if (!Double.isFinite(bendRad) || !Double.isFinite(rateRadPerS)) {
            throw new SimulationFailure(timeS, "joint J" + (k + 1) + " " + axis + " bend or rate is not finite");
        }
        if (Math.abs(bendRad) > Math.PI) {
            throw new SimulationFailure(timeS, String.format(Locale.ROOT,
                    "joint J%d %s bend %.3g rad is beyond ±π: the body folds through itself", k + 1, axis, bendRad));
        }
    }
}
