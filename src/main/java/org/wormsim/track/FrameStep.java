package org.wormsim.track;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * One frame of {@link Tracker}: its detections linked to the open targets by the Kuhn–Munkres
 * algorithm (JGraphT, {@link Assignment}) per connected component of the candidate graph, then
 * partings ({@link Parting}), touching joins, PARTs and new tracks (from worm-shaped detections
 * only), in that order.
 */
final class FrameStep {
    private final Tracker.Settings settings;
    private final Ledger ledger;
    private final int frame;
    private final List<Detection> dets;
    private final List<Target> targets;
    private final boolean firstFrame;
    private final List<List<TrackState>> holders = new ArrayList<>();
    private final Group[] groupOn;
    private final boolean[] taken;
    private final boolean[] continuing;
    private final Set<TrackState> afterTouch = new LinkedHashSet<>();
    private final List<TrackState> unplacedAfterPart = new ArrayList<>();
    private final List<Placement> out = new ArrayList<>();

    FrameStep(Tracker.Settings settings, Ledger ledger, int frame, List<Detection> dets, List<Target> targets,
            boolean firstFrame) {
        this.settings = settings;
        this.ledger = ledger;
        this.frame = frame;
        this.dets = List.copyOf(dets);
        this.targets = targets;
        this.firstFrame = firstFrame;
        for (int j = 0; j < dets.size(); j++) {
            holders.add(new ArrayList<>());
        }
        groupOn = new Group[dets.size()];
        taken = new boolean[dets.size()];
        continuing = new boolean[dets.size()];
    }

    List<Placement> run() {
        int[] detOf = link();
        int[] linksTo = new int[dets.size()];
        for (int j : detOf) {
            if (j >= 0) {
                linksTo[j]++;
            }
        }
        List<Integer> parting = new ArrayList<>();
        for (int k = 0; k < targets.size(); k++) {
            int j = detOf[k];
            if (targets.get(k) instanceof Group && (j < 0 || linksTo[j] == 1)) {
                parting.add(k);
            } else if (j >= 0) {
                hold(j, targets.get(k));
            }
        }
        for (int k : parting) {
            part((Group) targets.get(k), detOf[k], linksTo);
        }
        join(detOf);
        apply();
        parts();
        for (int j = 0; j < dets.size(); j++) {
            if (!taken[j] && dets.get(j).wormShaped()) {
                Detection d = dets.get(j);
                start(j, firstFrame ? TrackStart.FIRST_FRAME : d.atEdge() ? TrackStart.FIELD_EDGE : TrackStart.APPEARED);
            }
        }
        out.sort(Comparator.comparingInt(Placement::trackId).thenComparing(Placement::role)
                .thenComparingInt(Placement::detection));
        return List.copyOf(out);
    }

    private void hold(int j, Target t) {
        holders.get(j).addAll(members(t));
        taken[j] = true;
        if (t instanceof Group g && groupOn[j] == null) {
            groupOn[j] = g;
        }
    }

    /**
     * How far a target may be from where it is predicted, px: maxStepPx a frame, growing as the
     * square root of the frames it has coasted (a worm's heading wanders while unseen, a random walk
     * about the prediction), so that a long-unseen track does not reach out to a neighbour.
     */
    private double reach(Target t) {
        return settings.maxStepPx() * Math.sqrt(t.coastFrames(frame));
    }

    private double linkCost(Target t, Detection d) {
        double reach = reach(t);
        if (!t.predictedBox(frame).meets(d.box(), reach)) {
            return Double.NaN;
        }
        double c = Math.hypot(d.xPx() - t.predictedXPx(frame), d.yPx() - t.predictedYPx(frame)) / reach
                + Math.abs(Math.log(d.areaPx() / t.expectedAreaPx()));
        return Math.min(c, 2 * Tracker.LINK_GATE);
    }

    /** For each target, the detection it is linked to, or −1. */
    private int[] link() {
        int u = targets.size();
        int n = dets.size();
        double[][] cost = new double[u][n];
        int[] detOf = new int[u];
        Arrays.fill(detOf, -1);
        int[] bestOf = new int[u];
        for (int k = 0; k < u; k++) {
            bestOf[k] = -1;
            for (int j = 0; j < n; j++) {
                cost[k][j] = linkCost(targets.get(k), dets.get(j));
                if (!Double.isNaN(cost[k][j]) && cost[k][j] < Tracker.LINK_GATE
                        && (bestOf[k] < 0 || cost[k][j] < cost[k][bestOf[k]])) {
                    bestOf[k] = j;
                }
            }
        }
        boolean[] fixedDet = new boolean[n];
        for (int j = 0; j < n; j++) {
            List<Integer> sharers = new ArrayList<>();
            List<TrackState> worms = new ArrayList<>();
            for (int k = 0; k < u; k++) {
                if (bestOf[k] == j) {
                    sharers.add(k);
                    worms.addAll(members(targets.get(k)));
                }
            }
            if (sharers.size() >= 2 && holds(dets.get(j), worms)) {
                for (int k : sharers) {
                    detOf[k] = j;
                }
                fixedDet[j] = true;
            }
        }
        boolean[] fixedRow = new boolean[u];
        for (int k = 0; k < u; k++) {
            fixedRow[k] = detOf[k] >= 0;
        }
        int[] free = Assignment.perComponent(cost, fixedRow, fixedDet, Tracker.LINK_GATE);
        for (int k = 0; k < u; k++) {
            detOf[k] = fixedRow[k] ? detOf[k] : free[k];
        }
        return detOf;
    }

    /** A group linked to {@code j} (or to nothing): parted when two or more worm-sized detections near it are free. */
    private void part(Group g, int j, int[] linksTo) {
        List<TrackState> members = g.members();
        double smallest = members.stream().mapToDouble(TrackState::typicalAreaPx).min().orElseThrow();
        double reach = reach(g);
        List<Integer> pieces = new ArrayList<>();
        for (int i = 0; i < dets.size(); i++) {
            Detection d = dets.get(i);
            if (i == j || (!taken[i] && linksTo[i] == 0 && g.predictedBox(frame).meets(d.box(), reach)
                    && d.areaPx() >= settings.partAreaFraction() * smallest)) {
                pieces.add(i);
            }
        }
        boolean shrunk = pieces.size() == 1 && members.size() >= 2 && !holds(dets.get(pieces.get(0)), members);
        if (pieces.size() < 2 && !shrunk) {
            if (j >= 0) {
                hold(j, g);
            }
            return;
        }
        int[] pieceOf = Parting.relink(members, pieces.stream().map(dets::get).toList(), frame,
                settings.maxStepPx(), settings.ambiguityMargin());
        if (pieceOf == null) {
            for (TrackState m : members) {
                m.end(TrackEnd.SPLIT_AFTER_TOUCH);
                ledger.countSplit();
            }
            double mean = members.stream().mapToDouble(TrackState::typicalAreaPx).average().orElseThrow();
            for (int p : pieces) {
                startSplit(p, (int) Math.max(1, Math.min(members.size(), Math.round(dets.get(p).areaPx() / mean))));
            }
            return;
        }
        for (int m = 0; m < members.size(); m++) {
            TrackState t = members.get(m);
            t.setGroup(null);
            if (pieceOf[m] >= 0) {
                int p = pieces.get(pieceOf[m]);
                holders.get(p).add(t);
                taken[p] = true;
                afterTouch.add(t);
            } else {
                unplacedAfterPart.add(t);
            }
        }
        for (int p : pieces) {
            continuing[p] = holders.get(p).size() >= 2;
        }
    }

    /** Unlinked tracks alone join a detection large enough for them and its holders. */
    private void join(int[] detOf) {
        List<List<TrackState>> pending = new ArrayList<>();
        dets.forEach(d -> pending.add(new ArrayList<>()));
        List<TrackState> unlinked = new ArrayList<>(unplacedAfterPart);
        for (int k = 0; k < targets.size(); k++) {
            if (detOf[k] < 0 && targets.get(k) instanceof TrackState t && t.open()) {
                unlinked.add(t);
            }
        }
        unlinked.sort(Comparator.comparingInt(TrackState::id));
        for (TrackState t : unlinked) {
            int best = -1;
            double bestPx = Double.POSITIVE_INFINITY;
            for (int j = 0; j < dets.size(); j++) {
                Detection d = dets.get(j);
                List<TrackState> worms = new ArrayList<>(taken[j] ? holders.get(j) : pending.get(j));
                worms.add(t);
                boolean open = taken[j] ? !holders.get(j).isEmpty() : true;
                double px = d.box().distancePx(t.predictedXPx(frame), t.predictedYPx(frame));
                boolean close = px <= settings.maxStepPx();
                if (open && close && px < bestPx && holds(d, worms)
                        && d.areaPx() >= settings.mergeAreaRatio() * t.typicalAreaPx()) {
                    best = j;
                    bestPx = px;
                }
            }
            if (best >= 0) {
                (taken[best] ? holders : pending).get(best).add(t);
            }
        }
        for (int j = 0; j < dets.size(); j++) {
            if (pending.get(j).size() >= 2) {
                holders.get(j).addAll(pending.get(j));
                taken[j] = true;
            }
        }
    }

    /** Places the holders of each detection: alone, or touching as a group. */
    private void apply() {
        for (int j = 0; j < dets.size(); j++) {
            List<TrackState> h = holders.get(j);
            Detection d = dets.get(j);
            if (h.isEmpty()) {
                continue;
            }
            boolean touching = h.size() >= 2
                    || (!d.atEdge() && h.get(0).seenWhole() && d.areaPx() >= settings.mergeAreaRatio() * h.get(0).wholeAreaPx());
            if (!touching) {
                TrackState t = h.get(0);
                if (afterTouch.contains(t) || t.group() != null) {
                    t.placeAloneAfterTouch(frame, d);
                } else {
                    t.placeAlone(frame, d);
                }
                t.setGroup(null);
                out.add(new Placement(t.id(), j, Role.ALONE));
            } else {
                Group g = groupOn[j];
                if (g == null) {
                    g = new Group(h, frame, d);
                    if (!continuing[j] && !(h.size() == 1 && afterTouch.contains(h.get(0)))) {
                        ledger.countTouchingEpisode();
                        h.forEach(TrackState::countTouchingEpisode);
                    }
                } else {
                    List<TrackState> before = g.members();
                    List<TrackState> newcomers = h.stream().filter(t -> !before.contains(t)).toList();
                    newcomers.forEach(TrackState::countTouchingEpisode);
                    g.add(newcomers);
                    g.place(frame, d);
                }
                h.sort(Comparator.comparingInt(TrackState::id));
                for (TrackState t : h) {
                    t.setGroup(g);
                    t.placeTouching(frame, d);
                    out.add(new Placement(t.id(), j, Role.TOUCHING));
                }
            }
        }
    }

    /**
     * A free detection near a placed track's box is a PART of it when it is smaller than
     * partAreaFraction of the track's typical area, or when it makes up what the track's own
     * detection lacks ({@link #completes}).
     */
    private void parts() {
        for (int j = 0; j < dets.size(); j++) {
            if (taken[j]) {
                continue;
            }
            Detection d = dets.get(j);
            TrackState owner = null;
            double ownerGapPx = Double.POSITIVE_INFINITY;
            for (int i = 0; i < dets.size(); i++) {
                double gap = dets.get(i).box().gapPx(d.box());
                for (TrackState t : holders.get(i)) {
                    boolean piece = d.areaPx() < settings.partAreaFraction() * t.typicalAreaPx()
                            || holders.get(i).size() == 1 && completes(dets.get(i), d, t);
                    if (gap <= settings.maxStepPx() && piece
                            && (gap < ownerGapPx || (gap == ownerGapPx && t.id() < owner.id()))) {
                        owner = t;
                        ownerGapPx = gap;
                    }
                }
            }
            if (owner != null) {
                out.add(new Placement(owner.id(), j, Role.PART));
                taken[j] = true;
            }
        }
    }

    /**
     * Whether {@code piece} makes up what {@code t}'s own detection lacks: together they come nearer
     * its typical area than its detection alone (a worm whose region fell apart into two, e.g. across
     * a light body core).
     */
    private static boolean completes(Detection own, Detection piece, TrackState t) {
        double alone = Math.abs(Math.log(own.areaPx() / t.typicalAreaPx()));
        double both = Math.abs(Math.log((own.areaPx() + piece.areaPx()) / t.typicalAreaPx()));
        return both < alone;
    }

    /**
     * New tracks on piece {@code j} of a group whose identities were given up: one alone, or, when
     * the piece holds {@code worms} ≥ 2 worms still touching, that many, touching as a new group
     * (each starting with an equal share of the piece's area as its own).
     */
    private void startSplit(int j, int worms) {
        if (worms == 1) {
            start(j, TrackStart.SPLIT_AFTER_TOUCH);
            return;
        }
        Detection d = dets.get(j);
        Detection share = new Detection(d.box(), d.xPx(), d.yPx(), Math.max(1, d.areaPx() / worms), d.atEdge(),
                d.wormShaped());
        for (int k = 0; k < worms; k++) {
            holders.get(j).add(ledger.start(frame, TrackStart.SPLIT_AFTER_TOUCH, share));
        }
        taken[j] = true;
        continuing[j] = true;
    }

    private void start(int j, TrackStart how) {
        TrackState t = ledger.start(frame, how, dets.get(j));
        taken[j] = true;
        out.add(new Placement(t.id(), j, Role.ALONE));
    }

    private static List<TrackState> members(Target t) {
        return t instanceof Group g ? g.members() : List.of((TrackState) t);
    }

    /**
     * Whether {@code d} is large enough to hold all of {@code worms} touching: at least the sum of
     * their typical areas less (2 − mergeAreaRatio) of the smallest (two equal worms crossing cover
     * mergeAreaRatio of one; a fragment of one worm next to another is not a second worm).
     */
    private boolean holds(Detection d, List<TrackState> worms) {
        int n = worms.size();
        if (n < 2) {
            return true;
        }
        double sum = worms.stream().mapToDouble(TrackState::typicalAreaPx).sum();
        double smallest = worms.stream().mapToDouble(TrackState::typicalAreaPx).min().orElseThrow();
        return d.areaPx() >= sum - (2 - settings.mergeAreaRatio()) * smallest;
    }
}
