package org.wormsim.track;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/** Touching episodes: two worms crossing keep their identities; a parting with no cue is split, not guessed. */
class TrackerTouchingTest {
    private static final Box FIELD = new Box(0, 0, 400, 300);
    private static final Tracker.Settings SETTINGS = new Tracker.Settings(10, 3, 1.5, 0.5, 0.5);

    @Test
    void twoWormsCrossingKeepTheirIdsAndTouchForOneEpisode() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 32; t++) {
            Detection a = Blobs.worm(40 + 4 * t, 100, 30, 8, 200, FIELD);
            Detection b = Blobs.worm(160 - 4 * t, 104, 30, 8, 200, FIELD);
            boolean touching = t >= 12 && t <= 19;
            boolean parted = t > 19;
            // after parting, list B first so that keeping ids by list order would swap them
            List<Detection> dets = touching ? List.of(Blobs.merged(List.of(a, b), 0.05)) : parted ? List.of(b, a) : List.of(a, b);
            List<Placement> ps = tracker.next(t, dets);
            assertEquals(2, ps.size(), "frame " + t + ": " + ps);
            if (touching) {
                assertEquals(List.of(new Placement(1, 0, Role.TOUCHING), new Placement(2, 0, Role.TOUCHING)), ps, "frame " + t);
            } else if (parted) {
                assertEquals(List.of(new Placement(1, 1, Role.ALONE), new Placement(2, 0, Role.ALONE)), ps, "frame " + t);
            } else {
                assertEquals(List.of(new Placement(1, 0, Role.ALONE), new Placement(2, 1, Role.ALONE)), ps, "frame " + t);
            }
        }
        assertEquals(new Tracker.Summary(2, 1, 0), tracker.summary());
        assertEquals(List.of(new Track(1, 0, 31, TrackStart.FIRST_FRAME, TrackEnd.CLIP_END, 1),
                new Track(2, 0, 31, TrackStart.FIRST_FRAME, TrackEnd.CLIP_END, 1)), tracker.finish());
    }

    @Test
    void equalStationaryWormsPartingSymmetricallyAreSplitNotGuessed() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 20; t++) {
            List<Detection> dets;
            if (t < 5) {
                dets = List.of(Blobs.worm(80, 100, 30, 8, 200, FIELD), Blobs.worm(120, 100, 30, 8, 200, FIELD));
            } else if (t <= 12) {
                dets = List.of(Blobs.worm(100, 100, 40, 10, 380, FIELD));
            } else {
                // the pieces lie across the line the worms came from: each as near to either worm
                dets = List.of(Blobs.worm(100, 90, 30, 8, 200, FIELD), Blobs.worm(100, 110, 30, 8, 200, FIELD));
            }
            List<Placement> ps = tracker.next(t, dets);
            if (t >= 5 && t <= 12) {
                assertEquals(List.of(new Placement(1, 0, Role.TOUCHING), new Placement(2, 0, Role.TOUCHING)), ps, "frame " + t);
            }
            if (t >= 13) {
                assertEquals(List.of(new Placement(3, 0, Role.ALONE), new Placement(4, 1, Role.ALONE)), ps, "frame " + t);
            }
        }
        assertEquals(new Tracker.Summary(4, 1, 2), tracker.summary());
        assertEquals(List.of(new Track(1, 0, 12, TrackStart.FIRST_FRAME, TrackEnd.SPLIT_AFTER_TOUCH, 1),
                new Track(2, 0, 12, TrackStart.FIRST_FRAME, TrackEnd.SPLIT_AFTER_TOUCH, 1),
                new Track(3, 13, 19, TrackStart.SPLIT_AFTER_TOUCH, TrackEnd.CLIP_END, 0),
                new Track(4, 13, 19, TrackStart.SPLIT_AFTER_TOUCH, TrackEnd.CLIP_END, 0)), tracker.finish());
    }

    @Test
    void wormsPartingBackWhereTheyStoodKeepTheirIds() {
        Tracker tracker = new Tracker(SETTINGS);
        List<List<Placement>> all = new ArrayList<>();
        for (int t = 0; t < 20; t++) {
            Detection a = Blobs.worm(80, 100, 30, 8, 200, FIELD);
            Detection b = Blobs.worm(120, 100, 30, 8, 200, FIELD);
            List<Detection> dets = t >= 5 && t <= 12 ? List.of(Blobs.worm(100, 100, 40, 10, 380, FIELD))
                    : t > 12 ? List.of(b, a) : List.of(a, b);
            all.add(tracker.next(t, dets));
        }
        assertEquals(new Tracker.Summary(2, 1, 0), tracker.summary());
        List<Placement> last = all.get(19);
        assertNotNull(Blobs.of(last, 1));
        assertEquals(1, Blobs.of(last, 1).detection(), "worm 1 stood on the left, listed second");
        assertEquals(0, Blobs.of(last, 2).detection());
    }

    @Test
    void aThirdWormJoiningAGroupAndAllPartingInTheirDirectionsKeepsThreeIds() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 40; t++) {
            Detection a = Blobs.worm(40 + 4 * t, 100, 30, 8, 200, FIELD);
            Detection b = Blobs.worm(200 - 4 * t, 100, 30, 8, 200, FIELD);
            Detection c = Blobs.worm(120, 20 + 4 * t, 8, 30, 200, FIELD);
            boolean touching = t >= 17 && t <= 23;
            List<Detection> dets = touching ? List.of(Blobs.merged(List.of(a, b, c), 0.1))
                    : t > 23 ? List.of(a, c, b) : List.of(c, b, a);
            List<Placement> ps = tracker.next(t, dets);
            if (touching) {
                assertEquals(3, ps.stream().filter(p -> p.role() == Role.TOUCHING).count(), "frame " + t + ": " + ps);
            }
            if (t > 23) {
                // ids from frame 0: 1 = c, 2 = b, 3 = a; listed now as a, c, b
                assertEquals(List.of(new Placement(1, 1, Role.ALONE), new Placement(2, 2, Role.ALONE),
                        new Placement(3, 0, Role.ALONE)), ps, "frame " + t);
            }
        }
        assertEquals(new Tracker.Summary(3, 1, 0), tracker.summary());
    }
}
