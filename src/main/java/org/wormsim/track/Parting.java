package org.wormsim.track;

import java.util.ArrayList;
import java.util.List;

/**
 * Re-links the members of a touching group to the detections its blob parted into, from each
 * member's pre-touch state, by the Kuhn–Munkres algorithm ({@link Assignment}, JGraphT), and gives
 * the identities up when the best re-link does not beat the second best (Murty's ranking) by the
 * ambiguity margin. A member's cost for a detection is the distance from its predicted position
 * (pre-touch centroid plus pre-touch velocity times the frames since, at most
 * {@value TrackState#MAX_COAST_FRAMES}) in units of maxStepPx, plus |ln| of the area ratio, plus
 * the angle (radians) between its pre-touch velocity and the way from its pre-touch centroid to
 * the detection, weighted by its pre-touch speed (full weight from
 * {@value #FULL_DIRECTION_WEIGHT_STEP_FRACTION} × maxStepPx per frame). The position and direction
 * terms are divided by √(frames since the pre-touch state): a worm's position and heading diffuse
 * while it is hidden in the blob, so after a long touch the cues weigh less and an unclear parting
 * is split rather than guessed. A detection large enough for k worms offers k slots, so that
 * members may stay merged on it.
 */
final class Parting {
    /** Groups of more members than this are not re-linked but split. */
    static final int MAX_RELINKED_MEMBERS = 6;
    static final double FULL_DIRECTION_WEIGHT_STEP_FRACTION = 0.25;
    /** Leaving a member unlinked costs this: a member takes a detection whenever there is one. */
    private static final double GATE = 256;
    private static final double MAX_PAIR_COST = 200;

    private Parting() {
    }

    /**
     * For each member (in order), the index into {@code pieces} it is re-linked to, −1 for a
     * member left without one; null when the re-link is ambiguous and the identities must be split.
     */
    static int[] relink(List<TrackState> members, List<Detection> pieces, int frame, double maxStepPx,
            double ambiguityMargin) {
        if (members.size() > MAX_RELINKED_MEMBERS) {
            return null;
        }
        double meanAreaPx = members.stream().mapToDouble(TrackState::typicalAreaPx).average().orElseThrow();
        List<Integer> pieceOfSlot = new ArrayList<>();
        List<Integer> capacityOfSlot = new ArrayList<>();
        for (int p = 0; p < pieces.size(); p++) {
            int capacity = (int) Math.max(1, Math.min(members.size(), Math.round(pieces.get(p).areaPx() / meanAreaPx)));
            for (int k = 0; k < capacity; k++) {
                pieceOfSlot.add(p);
                capacityOfSlot.add(capacity);
            }
        }
        int slots = pieceOfSlot.size();
        double[][] cost = new double[members.size()][slots];
        int[] decision = new int[slots];
        for (int s = 0; s < slots; s++) {
            decision[s] = pieceOfSlot.get(s);
            for (int m = 0; m < members.size(); m++) {
                cost[m][s] = cost(members.get(m), pieces.get(pieceOfSlot.get(s)), capacityOfSlot.get(s), frame, maxStepPx);
            }
        }
        Assignment best = Assignment.best(cost, slots, GATE);
        double second = Assignment.secondBestCost(cost, slots, GATE, decision, best);
        if (second - best.cost() < ambiguityMargin) {
            return null;
        }
        int[] pieceOf = new int[members.size()];
        for (int m = 0; m < members.size(); m++) {
            int s = best.columnOf(m);
            pieceOf[m] = s < 0 ? -1 : pieceOfSlot.get(s);
        }
        return pieceOf;
    }

    /** The cost of member {@code t} being on {@code d}, a detection holding {@code capacity} worms. */
    static double cost(TrackState t, Detection d, int capacity, int frame, double maxStepPx) {
        int e = Math.max(1, Math.min(TrackState.MAX_COAST_FRAMES, frame - t.aloneFrame()));
        double vx = t.vxPxPerFrame();
        double vy = t.vyPxPerFrame();
        double uncertainty = Math.sqrt(Math.max(1, frame - t.aloneFrame()));
        double position = Math.hypot(d.xPx() - (t.xPx() + vx * e), d.yPx() - (t.yPx() + vy * e)) / (maxStepPx * uncertainty);
        double size = Math.abs(Math.log(d.areaPx() / (capacity * t.typicalAreaPx())));
        double speed = Math.hypot(vx, vy);
        double dx = d.xPx() - t.xPx();
        double dy = d.yPx() - t.yPx();
        double way = Math.hypot(dx, dy);
        double direction = 0;
        if (speed > 0 && way > 0) {
            double cos = Math.max(-1, Math.min(1, (vx * dx + vy * dy) / (speed * way)));
            double weight = Math.min(1, speed / (FULL_DIRECTION_WEIGHT_STEP_FRACTION * maxStepPx));
            direction = weight * Math.acos(cos) / uncertainty;
        }
        return Math.min(MAX_PAIR_COST, position + size + direction);
    }
}
