package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Roi;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;

/** The default pipeline (and the OpenCV adaptive threshold) on the three real clips in {@code data/}. */
class RealClipsTest {
    private static final Path WORMPOSE = Path.of("data/wormpose-sample");
    private static final Path BROEKMANS = Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi");
    private static final Path TIERPSY = Path.of("data/tierpsy-lowres/test.avi");
    private static final Box LEFT_PANEL = new Box(25, 61, 691, 515);

    /** One analysed frame. */
    private record Result(int index, FrameStatus status, Spine path) {
    }

    private static List<Result> analyze(Path input, Box roi, double fps, int from, int to, String method) {
        AnalyzerConfig cfg = AnalyzerConfig.loader().load(null, List.of("threshold.method=\"" + method + "\""));
        List<Result> out = new ArrayList<>();
        try (FrameSource src = FrameSource.open(input, new Roi(roi), fps, new FrameRange(from, to))) {
            FrameAnalyzer a = new FrameAnalyzer(cfg, src.roi());
            SourceFrame f;
            while ((f = src.next()) != null) {
                FrameAnalysis r = f.decoded() ? a.analyze(f.image()) : null;
                out.add(new Result(f.index(), r == null ? FrameStatus.DECODE_ERROR : r.status(), r == null ? null : r.pathPx()));
            }
        }
        return out;
    }

    @Test
    void wormposeSampleMatchesTheIndependentTrackersCentreLines() throws Exception {
        List<Result> ours = analyze(WORMPOSE.resolve("frames"), null, 15, 0, -1, "local");
        assertEquals(500, ours.size(), "every frame gives a result");
        int[] agree = agreement(ours, 2.0, 0.15);
        assertEquals(agree[1], agree[0], "frames that agree");
    }

    @Test
    void adaptiveThresholdAlsoFollowsTheWormposeCentreLines() throws Exception {
        List<Result> ours = analyze(WORMPOSE.resolve("frames"), null, 15, 0, -1, "adaptive");
        int[] agree = agreement(ours, 2.0, 0.15);
        assertEquals(agree[1], agree[0], "frames that agree");
    }

    @Test
    void broekmansForwardCrawlInTheLeftPanelIsOkOnEveryFrame() {
        for (String method : new String[] {"local", "adaptive"}) {
            List<Result> r = analyze(BROEKMANS, LEFT_PANEL, Double.NaN, 0, 180, method);
            assertEquals(181, r.size());
            long ok = r.stream().filter(x -> x.status() == FrameStatus.OK).count();
            assertEquals(181, ok, method + ": frames ok of 181");
            for (Result x : r) {
                if (x.path() != null) {
                    for (int i = 0; i < x.path().size(); i++) {
                        assertTrue(LEFT_PANEL.x() <= x.path().x(i) && x.path().x(i) < LEFT_PANEL.right()
                                && LEFT_PANEL.y() <= x.path().y(i) && x.path().y(i) < LEFT_PANEL.bottom(),
                                "path in full-frame pixels inside the ROI");
                    }
                    assertTrue(x.path().length() > 150, "an adult worm is long here: " + x.path().length());
                }
            }
        }
    }

    @Test
    void tierpsyLowResClipRunsThroughWithEveryFrameAccountedFor() {
        List<Result> r = analyze(TIERPSY, null, Double.NaN, 0, -1, "local");
        assertEquals(563, r.size());
        for (int i = 0; i < r.size(); i++) {
            assertEquals(i, r.get(i).index());
        }
        long ok = r.stream().filter(x -> x.status() == FrameStatus.OK).count();
        assertTrue(ok >= 0.9 * 563, "light worm on black found by auto polarity: " + ok + " ok");
    }

    /**
     * On frames where skeletons.csv has points: {frames where the median distance from their
     * points to our path ≤ maxMedianPx and our length is within relLength of theirs, such frames}.
     * Tierpsy's centre lines stop short of the tips (its width at their end points is 6.5 px
     * against 10.6 px mid-body) while ours reach them (EndExtension), so "our length" is that of
     * the stretch of our path between the points nearest their two ends.
     */
    private static int[] agreement(List<Result> ours, double maxMedianPx, double relLength) throws Exception {
        List<String> lines = Files.readAllLines(WORMPOSE.resolve("skeletons.csv"));
        assertTrue(lines.get(0).startsWith("frame,x00,y00,x01,y01"), "layout frame,x00,y00,…");
        int have = 0;
        int good = 0;
        for (String line : lines.subList(1, lines.size())) {
            String[] c = line.split(",", -1);
            if (c[1].isEmpty()) {
                continue;
            }
            have++;
            Spine p = ours.get(Integer.parseInt(c[0])).path();
            if (p == null || p.size() < 2) {
                continue;
            }
            int n = (c.length - 1) / 2;
            double[] d = new double[n];
            double theirs = 0;
            for (int k = 0; k < n; k++) {
                double x = Double.parseDouble(c[1 + 2 * k]);
                double y = Double.parseDouble(c[2 + 2 * k]);
                if (k > 0) {
                    theirs += Math.hypot(x - Double.parseDouble(c[2 * k - 1]), y - Double.parseDouble(c[2 * k]));
                }
                d[k] = PathDistance.nearest(x, y, p)[0];
            }
            double oursLen = Math.abs(PathDistance.nearest(Double.parseDouble(c[1]), Double.parseDouble(c[2]), p)[1]
                    - PathDistance.nearest(Double.parseDouble(c[2 * n - 1]), Double.parseDouble(c[2 * n]), p)[1]);
            Arrays.sort(d);
            if (d[n / 2] <= maxMedianPx && Math.abs(oursLen / theirs - 1) <= relLength) {
                good++;
            }
        }
        assertEquals(272, have, "skeletons.csv has points on 272 frames");
        System.out.println("wormpose agreement: " + good + " of " + have);
        return new int[] {good, have};
    }
}
