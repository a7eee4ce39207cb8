package org.wormsim.track;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/** Tracks starting and ending at the field's edge, appearing inside it, and pieces of a worm's body. */
class TrackerEdgeAndPartTest {
    private static final Box FIELD = new Box(0, 0, 200, 100);
    private static final Tracker.Settings SETTINGS = new Tracker.Settings(10, 2, 1.5, 0.5, 0.5);

    @Test
    void aWormLeavingAtTheEdgeEndsFieldEdgeAndOneEnteringStartsFieldEdge() {
        Tracker tracker = new Tracker(SETTINGS);
        int lastSeen = -1;
        for (int t = 0; t < 30; t++) {
            List<Detection> dets = new ArrayList<>();
            Detection leaving = Blobs.worm(120 + 5 * t, 30, 30, 8, 200, FIELD);
            if (leaving != null) {
                dets.add(leaving);
                lastSeen = t;
            }
            if (t >= 5) {
                dets.add(Blobs.worm(-10 + 3 * (t - 5), 70, 30, 8, 200, FIELD));
            }
            List<Placement> ps = tracker.next(t, dets);
            assertEquals(dets.size(), ps.size(), "frame " + t + ": " + ps);
        }
        assertTrue(lastSeen > 10 && lastSeen < 20, "the leaving worm leaves mid-clip: " + lastSeen);
        List<Track> tracks = tracker.finish();
        assertEquals(List.of(new Track(1, 0, lastSeen, TrackStart.FIRST_FRAME, TrackEnd.FIELD_EDGE, 0),
                new Track(2, 5, 29, TrackStart.FIELD_EDGE, TrackEnd.CLIP_END, 0)), tracks);
    }

    @Test
    void aWormVanishingInsideTheFieldEndsLostAndOneAppearingStartsAppeared() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 20; t++) {
            List<Detection> dets = new ArrayList<>();
            if (t < 8) {
                dets.add(Blobs.worm(40 + 2 * t, 30, 30, 8, 200, FIELD));
            }
            if (t >= 10) {
                dets.add(Blobs.worm(150, 70, 30, 8, 200, FIELD));
            }
            tracker.next(t, dets);
        }
        assertEquals(List.of(new Track(1, 0, 7, TrackStart.FIRST_FRAME, TrackEnd.LOST, 0),
                new Track(2, 10, 19, TrackStart.APPEARED, TrackEnd.CLIP_END, 0)), tracker.finish());
    }

    @Test
    void aTrackUnseenForNoMoreThanMaxMissingFramesKeepsItsId() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 20; t++) {
            boolean dropped = t == 6 || t == 7 || t == 12;
            tracker.next(t, dropped ? List.of() : List.of(Blobs.worm(40 + 3 * t, 50, 30, 8, 200, FIELD)));
        }
        assertEquals(List.of(new Track(1, 0, 19, TrackStart.FIRST_FRAME, TrackEnd.CLIP_END, 0)), tracker.finish());
    }

    @Test
    void aSmallFragmentNextToAWormIsAPartNotANewTrack() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 15; t++) {
            double x = 60 + 2 * t;
            boolean coiled = t >= 5 && t < 10;
            List<Detection> dets = new ArrayList<>();
            if (coiled) {
                // listed first, so that it is not the worm by being first
                dets.add(new Detection(new Box((int) x + 18, 46, 6, 6), x + 21, 49, 30, false));
                dets.add(Blobs.worm(x, 50, 30, 8, 170, FIELD));
            } else {
                dets.add(Blobs.worm(x, 50, 30, 8, 200, FIELD));
            }
            List<Placement> ps = tracker.next(t, dets);
            if (coiled) {
                assertEquals(List.of(new Placement(1, 1, Role.ALONE), new Placement(1, 0, Role.PART)), ps, "frame " + t);
            } else {
                assertEquals(List.of(new Placement(1, 0, Role.ALONE)), ps, "frame " + t);
            }
        }
        assertEquals(new Tracker.Summary(1, 0, 0), tracker.summary());
    }

    @Test
    void aWormWhoseRegionFallsApartInTwoNearHalvesStaysOneWorm() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 15; t++) {
            double x = 60 + 2 * t;
            List<Detection> dets = t >= 5 && t < 10
                    ? List.of(Blobs.worm(x - 8, 50, 16, 8, 110, FIELD), Blobs.worm(x + 8, 50, 14, 8, 90, FIELD))
                    : List.of(Blobs.worm(x, 50, 30, 8, 200, FIELD));
            List<Placement> ps = tracker.next(t, dets);
            assertEquals(1, ps.stream().filter(p -> p.role() != Role.PART).count(), "frame " + t + ": " + ps);
            assertTrue(ps.stream().allMatch(p -> p.trackId() == 1), "frame " + t + ": " + ps);
        }
        assertEquals(new Tracker.Summary(1, 0, 0), tracker.summary(), "a body split 55/45 is not a second worm");
    }

    /**
     * A light body core can split a coiled worm's region into a body and a piece for longer than
     * the {@value TrackState#AREA_HISTORY} frames its typical area is the median of, so that area
     * shrinks to the body's 130 px alone; the whole worm afterwards (200 px, more than 1.5 times
     * that) is no larger than it was before, and is one worm alone, not touching an unseen one.
     */
    @Test
    void aWormSplitLongerThanItsAreaHistoryIsAloneWhenItsRegionIsWholeAgain() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 70; t++) {
            double x = 40 + t;
            boolean split = t >= 20 && t < 50;
            List<Detection> dets = split
                    ? List.of(Blobs.worm(x - 3, 50, 24, 8, 130, FIELD), new Detection(new Box((int) x + 12, 46, 6, 8), x + 15, 50, 60, false))
                    : List.of(Blobs.worm(x, 50, 30, 8, 200, FIELD));
            List<Placement> ps = tracker.next(t, dets);
            assertEquals(split ? List.of(new Placement(1, 0, Role.ALONE), new Placement(1, 1, Role.PART))
                    : List.of(new Placement(1, 0, Role.ALONE)), ps, "frame " + t);
        }
        assertEquals(new Tracker.Summary(1, 0, 0), tracker.summary());
    }

    /** A tight coil hides part of the body for 30 frames (130 px of 200); uncoiled, the worm is alone again. */
    @Test
    void aWormWhoseCoilHidItsAreaIsAloneWhenItUncoils() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 70; t++) {
            boolean coiled = t >= 20 && t < 50;
            List<Placement> ps = tracker.next(t, List.of(coiled ? Blobs.worm(40 + t, 50, 16, 12, 130, FIELD)
                    : Blobs.worm(40 + t, 50, 30, 8, 200, FIELD)));
            assertEquals(List.of(new Placement(1, 0, Role.ALONE)), ps, "frame " + t);
        }
    }

    /**
     * The worm's first two frames come with an unseen neighbour on its region (400 px); the area it
     * is judged against is learned over a full history, so when an unseen worm lies on it later
     * (380 px, 1.9 times the worm's 200) it is touching.
     */
    @Test
    void anOutsizedFirstFrameDoesNotHideALaterTouch() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 40; t++) {
            int area = t < 2 ? 400 : t >= 30 ? 380 : 200;
            List<Placement> ps = tracker.next(t, List.of(Blobs.worm(40 + t, 50, 30, 8, area, FIELD)));
            assertEquals(List.of(new Placement(1, 0, t >= 30 ? Role.TOUCHING : Role.ALONE)), ps, "frame " + t);
        }
    }

    @Test
    void aBlipFarAwayNeverJoinsAWormAsATouchingPartner() {
        Tracker tracker = new Tracker(new Tracker.Settings(10, 10, 1.5, 0.5, 0.5));
        for (int t = 0; t < 20; t++) {
            List<Detection> dets = new ArrayList<>(List.of(Blobs.worm(100, 50, 30, 8, 200, FIELD)));
            if (t == 3) {
                dets.add(Blobs.worm(30, 85, 20, 8, 60, FIELD));
            }
            List<Placement> ps = tracker.next(t, dets);
            assertTrue(ps.stream().noneMatch(p -> p.role() == Role.TOUCHING), "frame " + t + ": " + ps);
        }
    }

    @Test
    void aRoundBlobNeverStartsATrackButAWormCurledIntoOneStaysFollowed() {
        Tracker tracker = new Tracker(SETTINGS);
        for (int t = 0; t < 12; t++) {
            Detection debris = new Detection(new Box(150, 40, 14, 14), 157, 47, 150, false, false);
            Detection worm = t >= 4 && t < 8 ? new Detection(new Box(58, 42, 16, 16), 66, 50, 190, false, false)
                    : Blobs.worm(66, 50, 30, 8, 200, FIELD);
            List<Placement> ps = tracker.next(t, List.of(debris, worm));
            assertEquals(List.of(new Placement(1, 1, Role.ALONE)), ps, "frame " + t);
        }
        assertEquals(1, tracker.summary().tracks());
    }

    @Test
    void aSmallDetectionFarFromEveryWormIsANewTrack() {
        Tracker tracker = new Tracker(SETTINGS);
        tracker.next(0, List.of(Blobs.worm(60, 50, 30, 8, 200, FIELD)));
        List<Placement> ps = tracker.next(1, List.of(Blobs.worm(62, 50, 30, 8, 200, FIELD),
                new Detection(new Box(150, 46, 6, 6), 153, 49, 30, false)));
        assertEquals(List.of(new Placement(1, 0, Role.ALONE), new Placement(2, 1, Role.ALONE)), ps);
    }
}
