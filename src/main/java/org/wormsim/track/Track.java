package org.wormsim.track;

/**
 * A finished track: id (1, 2, … in order of creation), first and last frame it was placed in, how
 * it started and ended, touching episodes it was in.
 *
 * @param id the track's id, ≥ 1
 * @param firstFrame first frame it was placed in
 * @param lastFrame last frame it was placed in, ≥ firstFrame
 * @param start how it started
 * @param end how it ended
 * @param touchingEpisodes touching episodes it was in, ≥ 0
 */
public record Track(int id, int firstFrame, int lastFrame, TrackStart start, TrackEnd end, int touchingEpisodes) {
    public Track {
        if (id < 1) {
            throw new IllegalArgumentException("id must be >= 1, got " + id);
        }
        if (lastFrame < firstFrame) {
            throw new IllegalArgumentException("lastFrame must be >= firstFrame " + firstFrame + ", got " + lastFrame);
        }
        if (start == null) {
            throw new IllegalArgumentException("start must not be null");
        }
        if (end == null) {
            throw new IllegalArgumentException("end must not be null");
        }
        if (touchingEpisodes < 0) {
            throw new IllegalArgumentException("touchingEpisodes must be >= 0, got " + touchingEpisodes);
        }
    }
}
