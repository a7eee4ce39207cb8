package org.wormsim.track;

import java.util.ArrayList;
import java.util.List;

/** A tracker's tracks, in order of creation (track i has id i + 1), and its counts of touching episodes and splits. */
final class Ledger {
    private final List<TrackState> tracks = new ArrayList<>();
    private int touchingEpisodes;
    private int splits;

    /** The tracks, live: the list the ledger adds to. */
    List<TrackState> tracks() {
        return tracks;
    }

    /** Starts a track, with the next id, on {@code d}. */
    TrackState start(int frame, TrackStart how, Detection d) {
        TrackState t = new TrackState(tracks.size() + 1, frame, how, d);
        tracks.add(t);
        return t;
    }

    int touchingEpisodes() {
        return touchingEpisodes;
    }

    int splits() {
        return splits;
    }

    void countTouchingEpisode() {
        touchingEpisodes++;
    }

    void countSplit() {
        splits++;
    }
}
