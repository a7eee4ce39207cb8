package org.wormsim.track;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/**
 * Thirty worms on seeded persistent random walks over 300 frames, overlapping worms seen as one
 * blob and a few detections dropped: no track ever changes worm while its worm is apart from the
 * others, every worm is placed in nearly every frame, and the same input gives the same output.
 */
class TrackerRandomWalkTest {
    private static final Box FIELD = new Box(0, 0, 1000, 1000);
    private static final int WORMS = 30;
    private static final int FRAMES = 300;
    private static final int LENGTH_PX = 30;
    private static final int WIDTH_PX = 6;
    private static final int AREA_PX = 150;
    private static final Tracker.Settings SETTINGS = new Tracker.Settings(8, 3, 1.5, 0.5, 0.5);

    /** One frame of the synthetic plate: the detections and, for each, the worms in it. */
    private record Frame(List<Detection> detections, List<List<Integer>> wormsOf, List<Box> boxOfWorm) {
    }

    private static List<Frame> plate(long seed) {
        Random rnd = new Random(seed);
        double[] x = new double[WORMS];
        double[] y = new double[WORMS];
        double[] heading = new double[WORMS];
        double[] speed = new double[WORMS];
        for (int w = 0; w < WORMS; w++) {
            x[w] = 60 + rnd.nextDouble() * 880;
            y[w] = 60 + rnd.nextDouble() * 880;
            heading[w] = rnd.nextDouble() * 2 * Math.PI;
            speed[w] = 1 + rnd.nextDouble() * 2;
        }
        List<Frame> frames = new ArrayList<>();
        for (int t = 0; t < FRAMES; t++) {
            List<Box> boxes = new ArrayList<>();
            List<Detection> single = new ArrayList<>();
            for (int w = 0; w < WORMS; w++) {
                if (t > 0) {
                    heading[w] += 0.08 * rnd.nextGaussian();
                    x[w] += speed[w] * Math.cos(heading[w]);
                    y[w] += speed[w] * Math.sin(heading[w]);
                    if (x[w] < 50 || x[w] > 950) {
                        heading[w] = Math.PI - heading[w];
                    }
                    if (y[w] < 50 || y[w] > 950) {
                        heading[w] = -heading[w];
                    }
                }
                int bw = (int) Math.round(Math.abs(LENGTH_PX * Math.cos(heading[w]))) + WIDTH_PX;
                int bh = (int) Math.round(Math.abs(LENGTH_PX * Math.sin(heading[w]))) + WIDTH_PX;
                Detection d = Blobs.worm(x[w], y[w], bw, bh, AREA_PX, FIELD);
                single.add(d);
                boxes.add(d.box());
            }
            // worms whose boxes overlap are one blob (union–find over overlaps)
            int[] root = new int[WORMS];
            for (int w = 0; w < WORMS; w++) {
                root[w] = w;
            }
            for (int a = 0; a < WORMS; a++) {
                for (int b = a + 1; b < WORMS; b++) {
                    if (overlap(boxes.get(a), boxes.get(b))) {
                        root[find(root, a)] = find(root, b);
                    }
                }
            }
            Map<Integer, List<Integer>> blobs = new java.util.TreeMap<>();
            for (int w = 0; w < WORMS; w++) {
                blobs.computeIfAbsent(find(root, w), k -> new ArrayList<>()).add(w);
            }
            List<Detection> dets = new ArrayList<>();
            List<List<Integer>> wormsOf = new ArrayList<>();
            for (List<Integer> ws : blobs.values()) {
                if (ws.size() == 1 && rnd.nextDouble() < 0.005) {
                    continue; // a dropped detection
                }
                dets.add(ws.size() == 1 ? single.get(ws.get(0)) : Blobs.merged(ws.stream().map(single::get).toList(), 0.1));
                wormsOf.add(ws);
            }
            // the detector's order is not the worms' order
            long shuffle = rnd.nextLong();
            List<Integer> order = new ArrayList<>();
            for (int i = 0; i < dets.size(); i++) {
                order.add(i);
            }
            java.util.Collections.shuffle(order, new Random(shuffle));
            frames.add(new Frame(order.stream().map(dets::get).toList(), order.stream().map(wormsOf::get).toList(), boxes));
        }
        return frames;
    }

    private static boolean overlap(Box a, Box b) {
        return a.x() < b.right() && b.x() < a.right() && a.y() < b.bottom() && b.y() < a.bottom();
    }

    private static int find(int[] root, int i) {
        while (root[i] != i) {
            i = root[i];
        }
        return i;
    }

    /** A worm whose box is at least 1 px from every other worm's box. */
    private static boolean apart(Frame f, int w) {
        Box a = f.boxOfWorm().get(w);
        for (int o = 0; o < WORMS; o++) {
            Box b = f.boxOfWorm().get(o);
            if (o != w && a.x() - 1 < b.right() && b.x() < a.right() + 1 && a.y() - 1 < b.bottom() && b.y() < a.bottom() + 1) {
                return false;
            }
        }
        return true;
    }

    @Test
    void thirtyRandomWalkingWormsAreNeverSwappedWhileApartAndAlmostAlwaysPlaced() {
        List<Frame> frames = plate(20240611L);
        Tracker tracker = new Tracker(SETTINGS);
        Map<Integer, Integer> wormOfTrack = new HashMap<>();
        int[] placedFrames = new int[WORMS];
        int apartChecks = 0;
        for (int t = 0; t < FRAMES; t++) {
            Frame f = frames.get(t);
            List<Placement> ps = tracker.next(t, f.detections());
            if (t == 0) {
                assertEquals(f.detections().size(), ps.size(), "every first-frame detection starts a track");
            }
            boolean[] placed = new boolean[WORMS];
            for (Placement p : ps) {
                List<Integer> ws = f.wormsOf().get(p.detection());
                ws.forEach(w -> placed[w] = true);
                // a track's worm is the one it first stood on alone, apart from the others (track i + 1 on the
                // i-th detection of frame 0); it must stay that worm whenever it is alone and apart again
                if (p.role() == Role.ALONE && ws.size() == 1 && apart(f, ws.get(0))) {
                    Integer before = wormOfTrack.putIfAbsent(p.trackId(), ws.get(0));
                    assertTrue(before == null || before.equals(ws.get(0)),
                            "frame " + t + ": track " + p.trackId() + " was worm " + before + ", now on worm " + ws.get(0));
                    apartChecks++;
                }
            }
            for (int w = 0; w < WORMS; w++) {
                placedFrames[w] += placed[w] ? 1 : 0;
            }
        }
        for (int w = 0; w < WORMS; w++) {
            assertTrue(placedFrames[w] >= 0.98 * FRAMES, "worm " + w + " placed in " + placedFrames[w] + " frames");
        }
        Tracker.Summary s = tracker.summary();
        assertTrue(s.touchingEpisodes() >= 3, "the walks cross: " + s);
        assertTrue(s.tracks() <= WORMS + 2 * s.splits() + 10, "few tracks beyond the worms and their splits: " + s);
        assertTrue(apartChecks > 0.8 * WORMS * FRAMES, "most placements checked: " + apartChecks);
    }

    @Test
    void theSameDetectionsGiveTheSamePlacements() {
        List<Frame> frames = plate(7L);
        List<List<Placement>> a = run(frames);
        List<List<Placement>> b = run(frames);
        assertEquals(a, b);
    }

    private static List<List<Placement>> run(List<Frame> frames) {
        Tracker tracker = new Tracker(SETTINGS);
        List<List<Placement>> out = new ArrayList<>();
        for (int t = 0; t < frames.size(); t++) {
            out.add(tracker.next(t, frames.get(t).detections()));
        }
        out.add(tracker.finish().stream().map(tr -> new Placement(tr.id(), tr.lastFrame(), Role.ALONE)).toList());
        return out;
    }
}
