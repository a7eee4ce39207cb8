package org.wormsim.track;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Links each frame's worm detections into tracks with identities. Each open track (or touching
 * group, followed as one blob) predicts its box and centroid by a constant-velocity model; a
 * detection whose box meets the predicted box grown by maxStepPx per frame coasted is a candidate,
 * costing the centroid distance over that reach plus |ln| of the area ratio, and targets are
 * assigned to detections by the Kuhn–Munkres algorithm (JGraphT, {@link Assignment}) with a gate
 * of {@value #LINK_GATE}, one problem per connected component of the candidate graph. Then, in
 * order: a touching group whose blob is replaced by two or more worm-sized detections near it is
 * re-linked from its members' pre-touch states ({@link Parting}) or split when that is ambiguous;
 * unlinked tracks whose prediction lies on (or within maxStepPx of) a detection large enough for
 * them and its holders join it as a touching group, as do two or more targets whose best
 * candidate is the same large detection; a track alone on a detection at least mergeAreaRatio times
 * the largest typical area it has had over a full area history (off the field's edge) is taken
 * as touching a worm no track follows; a small
 * unlinked detection near a placed track is a PART of it; every other unlinked detection starts a
 * track. A track unseen for more than maxMissingFrames ends. Ties go to the lower track id and the
 * lower detection index.
 *
 * <p>Not thread-safe: one tracker follows one clip, frame by frame.
 */
public final class Tracker {
    /** Leaving a target unlinked costs this in the linking assignment. */
    static final double LINK_GATE = 4.0;

    /**
     * maxStepPx: how far a worm's box may move between consecutive frames; maxMissingFrames: frames
     * a track may go unseen before it ends; mergeAreaRatio: a detection at least this many times a
     * track's typical area may hold two or more touching worms (e.g. 1.5); partAreaFraction: a new
     * detection smaller than this fraction of a nearby track's typical area, lying within maxStepPx
     * of that track's box, is a piece of that track's body (e.g. 0.5); ambiguityMargin: after a
     * touching episode, the best re-link must cost at least this much less than the next best, else
     * the identities are split (e.g. 0.5).
     */
    public record Settings(double maxStepPx, int maxMissingFrames, double mergeAreaRatio, double partAreaFraction,
            double ambiguityMargin) {
        public Settings {
            if (!(maxStepPx > 0) || !Double.isFinite(maxStepPx)) {
                throw new IllegalArgumentException("maxStepPx must be finite and > 0, got " + maxStepPx);
            }
            if (maxMissingFrames < 0) {
                throw new IllegalArgumentException("maxMissingFrames must be >= 0, got " + maxMissingFrames);
            }
            if (!(mergeAreaRatio > 1) || !Double.isFinite(mergeAreaRatio)) {
                throw new IllegalArgumentException("mergeAreaRatio must be finite and > 1, got " + mergeAreaRatio);
            }
            if (!(partAreaFraction > 0 && partAreaFraction < 1)) {
                throw new IllegalArgumentException("partAreaFraction must be in (0, 1), got " + partAreaFraction);
            }
            if (!(ambiguityMargin >= 0) || !Double.isFinite(ambiguityMargin)) {
                throw new IllegalArgumentException("ambiguityMargin must be finite and >= 0, got " + ambiguityMargin);
            }
        }
    }

    /** Counts so far: tracks, touching episodes, splits (identities given up after a touching episode). */
    public record Summary(int tracks, int touchingEpisodes, int splits) {
        public Summary {
            if (tracks < 0 || touchingEpisodes < 0 || splits < 0) {
                throw new IllegalArgumentException("tracks, touchingEpisodes and splits must be >= 0, got "
                        + tracks + ", " + touchingEpisodes + ", " + splits);
            }
        }
    }

    private final Settings settings;
    private final Ledger ledger = new Ledger();
    private final List<TrackState> tracks = ledger.tracks();
    private boolean started;
    private boolean finished;
    private int previousFrame;

    public Tracker(Settings settings) {
        if (settings == null) {
            throw new IllegalArgumentException("settings must not be null");
        }
        this.settings = settings;
    }

    /**
     * The next frame's detections (frames in increasing order; an empty list for a frame with
     * nothing or a frame that failed to decode). Returns a placement for every track present in
     * this frame, sorted by track id.
     */
    public List<Placement> next(int frame, List<Detection> detections) {
        if (finished) {
            throw new IllegalStateException("finish() was called");
        }
        if (started && frame <= previousFrame) {
            throw new IllegalArgumentException("frame must increase: " + frame + " after " + previousFrame);
        }
        if (detections == null || detections.stream().anyMatch(d -> d == null)) {
            throw new IllegalArgumentException("detections must be a list without nulls");
        }
        boolean firstFrame = !started;
        started = true;
        previousFrame = frame;
        endUnseen(frame);
        return new FrameStep(settings, ledger, frame, detections, targets(), firstFrame).run();
    }

    /** Ends the open tracks (CLIP_END) and returns every track, by id. */
    public List<Track> finish() {
        finished = true;
        for (TrackState t : tracks) {
            if (t.open()) {
                t.end(TrackEnd.CLIP_END);
            }
        }
        return tracks.stream().map(TrackState::track).toList();
    }

    /** Counts so far: tracks, touching episodes, splits (identities given up after a touching episode). */
    public Summary summary() {
        return new Summary(tracks.size(), ledger.touchingEpisodes(), ledger.splits());
    }

    private void endUnseen(int frame) {
        for (TrackState t : tracks) {
            if (t.open() && frame - t.lastFrame() - 1 > settings.maxMissingFrames()) {
                t.end(t.lastAtEdge() ? TrackEnd.FIELD_EDGE : TrackEnd.LOST);
            }
        }
    }

    /** The open tracks alone and the touching groups, in order of their lowest track id. */
    private List<Target> targets() {
        Set<Group> groups = new LinkedHashSet<>();
        for (TrackState t : tracks) {
            if (t.open() && t.group() != null) {
                groups.add(t.group());
            }
        }
        for (Group g : groups) {
            g.prune();
        }
        List<Target> out = new ArrayList<>();
        Set<Group> added = new LinkedHashSet<>();
        for (TrackState t : tracks) {
            if (!t.open()) {
                continue;
            }
            if (t.group() == null) {
                out.add(t);
            } else if (added.add(t.group())) {
                out.add(t.group());
            }
        }
        return out;
    }

}
