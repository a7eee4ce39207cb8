package org.wormsim.clip;

import org.wormsim.analyzer.PoseFit;

/**
 * Puts a coil's fits in one end order. The forward fits (from the clean frame before the coil,
 * each also tried from the backward fit of its frame) carry the ends' identity of that frame
 * through the coil and are taken wherever they ran; the clean frame after the coil is turned round
 * when it lies nearer the last forward fit turned. Without a clean frame before (a clip that
 * starts coiled) the backward fits are taken, in the end order of the clean frame after. Written
 * here: a comparison of node distances.
 */
final class Continuity {
    private Continuity() {
    }

    /** {@code nodes} of a chain in the other order. */
    static double[] reversed(double[] xy) {
        int n = xy.length / 2 - 1;
        double[] r = new double[xy.length];
        for (int k = 0; k <= n; k++) {
            r[2 * k] = xy[2 * (n - k)];
            r[2 * k + 1] = xy[2 * (n - k) + 1];
        }
        return r;
    }

    /**
     * The fit per frame (null where none ran): the forward ones when any ran, else the backward
     * ones; {@code flipAfter[0]} tells whether {@code after} must be turned round to continue them.
     *
     * @param after the clean frame after the coil's nodes, or null
     */
    static PoseFit.Result[] choose(PoseFit.Result[] fwd, PoseFit.Result[] bwd, double[] after, boolean[] flipAfter) {
        PoseFit.Result lastForward = last(fwd);
        flipAfter[0] = after != null && lastForward != null
                && distance(lastForward.nodesXY(), reversed(after)) < distance(lastForward.nodesXY(), after);
        return (lastForward != null ? fwd : bwd).clone();
    }

    /** The last non-null entry, or null. */
    private static PoseFit.Result last(PoseFit.Result[] r) {
        for (int i = r.length - 1; i >= 0; i--) {
            if (r[i] != null) {
                return r[i];
            }
        }
        return null;
    }

    /** {@code xy}, or its nodes in the other order when that lies nearer {@code ref} (a tie keeps {@code xy}). */
    static double[] orderedLike(double[] xy, double[] ref) {
        double[] turned = reversed(xy);
        return distance(xy, ref) <= distance(turned, ref) ? xy : turned;
    }

    /** Largest distance between corresponding nodes of two chains of the same length, px. */
    static double largestDistance(double[] a, double[] b) {
        double most = 0;
        for (int k = 0; k < a.length; k += 2) {
            most = Math.max(most, Math.hypot(a[k] - b[k], a[k + 1] - b[k + 1]));
        }
        return most;
    }

    /**
     * Mean distance between corresponding nodes of two chains of the same length, px. (√(dx² + dy²),
     * not {@code Math.hypot}: pixel distances cannot overflow, and hypot's care costs 5 times as much
     * in the slide search of {@link TrackSlide}.)
     */
    static double distance(double[] a, double[] b) {
        double sum = 0;
        for (int k = 0; k < a.length; k += 2) {
            double dx = a[k] - b[k];
            double dy = a[k + 1] - b[k + 1];
            sum += Math.sqrt(dx * dx + dy * dy);
        }
        return sum / (a.length / 2);
    }
}
