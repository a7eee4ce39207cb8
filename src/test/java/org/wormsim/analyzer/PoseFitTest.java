package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.wormsim.base.BinaryImage;

/**
 * The pose fit on silhouettes drawn from known centre lines: every pixel within the half-width of
 * the line is worm, so the true line is known exactly.
 */
class PoseFitTest {
    private static final int N = 24;
    private static final double LENGTH = 120;
    private static final double HALF = 5;

    /** Half-widths tapering to the tips, the shape the fit is told. */
    private static double[] profile() {
        double[] h = new double[N + 1];
        for (int i = 0; i <= N; i++) {
            double s = i / (double) N;
            h[i] = HALF * Math.sqrt(Math.max(0.05, 1 - Math.pow(2 * s - 1, 4)));
        }
        return h;
    }

    /** Nodes of a chain starting at (x0, y0) heading {@code dir} with turn {@code turn(k)} at node k. */
    static double[] chain(double x0, double y0, double dir, java.util.function.IntToDoubleFunction turn) {
        double[] xy = new double[2 * (N + 1)];
        xy[0] = x0;
        xy[1] = y0;
        double th = dir;
        double ds = LENGTH / N;
        for (int k = 0; k < N; k++) {
            if (k > 0) {
                th += turn.applyAsDouble(k);
            }
            xy[2 * k + 2] = xy[2 * k] + ds * Math.cos(th);
            xy[2 * k + 3] = xy[2 * k + 1] + ds * Math.sin(th);
        }
        return xy;
    }

    /** The silhouette of {@code nodes}: pixels whose centre lies within the local half-width of the line. */
    static BinaryImage draw(double[] nodes, double[] half, int w, int h) {
        boolean[] set = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int k = 0; k < N && !set[y * w + x]; k++) {
                    double ax = nodes[2 * k];
                    double ay = nodes[2 * k + 1];
                    double vx = nodes[2 * k + 2] - ax;
                    double vy = nodes[2 * k + 3] - ay;
                    double t = Math.max(0, Math.min(1, ((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy)));
                    double r = half[k] + t * (half[k + 1] - half[k]);
                    set[y * w + x] = Math.hypot(x - ax - t * vx, y - ay - t * vy) <= r;
                }
            }
        }
        return BinaryImage.of(w, h, set);
    }

    private static double[] errors(double[] a, double[] b) {
        double[] e = new double[a.length / 2];
        for (int i = 0; i < e.length; i++) {
            e[i] = Math.hypot(a[2 * i] - b[2 * i], a[2 * i + 1] - b[2 * i + 1]);
        }
        return e;
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s[s.length / 2];
    }

    /**
     * A line is judged as the fit judges its poses: the true line explains its own silhouette
     * (within the one-pixel margins), and the same line cut short by a quarter, drawn with the
     * worm's widths, leaves about a quarter of the worm's pixels unexplained.
     */
    @Test
    void aGivenLinesResidualIsNearZeroOnItsOwnSilhouetteAndAboutTheMissingShareWhenCutShort() {
        double[] truth = chain(30, 40, 0.2, k -> 0.12 * Math.sin(2 * Math.PI * k / N * 1.5));
        BinaryImage mask = draw(truth, profile(), 180, 140);
        PoseFit fit = new PoseFit(PoseFit.Settings.standard());
        PoseFit.Body body = new PoseFit.Body(LENGTH, profile());
        assertTrue(fit.residualOf(mask, mask, 0, 0, truth, body) < 0.02, "own line");
        double[] shortened = new double[truth.length];
        for (int i = 0; i <= N; i++) {
            // the nodes spread over the first three quarters of the line
            double at = 0.75 * i;
            int k = Math.min(N - 1, (int) at);
            double t = at - k;
            shortened[2 * i] = truth[2 * k] + t * (truth[2 * k + 2] - truth[2 * k]);
            shortened[2 * i + 1] = truth[2 * k + 1] + t * (truth[2 * k + 3] - truth[2 * k + 1]);
        }
        double r = fit.residualOf(mask, mask, 0, 0, shortened, body);
        assertTrue(r > 0.15 && r < 0.35, "a line a quarter short leaves " + r + " of the worm unexplained");
        assertTrue(fit.residualOf(mask, mask, -10, 0, truth, body) > 0.5, "the line placed 10 px off its silhouette");
    }

    @Test
    void aBentWormStartedRotatedAndShiftedIsFoundWithinAPixel() {
        double[] truth = chain(30, 40, 0.2, k -> 0.12 * Math.sin(2 * Math.PI * k / N * 1.5));
        double[] start = chain(33, 37, 0.35, k -> 0.08 * Math.sin(2 * Math.PI * (k + 2) / N * 1.5));
        PoseFit fit = new PoseFit(PoseFit.Settings.standard());
        PoseFit.Result r = fit.apply(draw(truth, profile(), 180, 140), 0, 0, start, new PoseFit.Body(LENGTH, profile()));
        double[] e = errors(r.nodesXY(), truth);
        assertTrue(median(e) < 1, "median error " + median(e));
        assertTrue(r.residual() < 0.1, "residual " + r.residual());
    }

    /**
     * The head curls onto the body (the silhouette's skeleton cuts across there); started from the
     * frame before, where the curl was a little less deep, the fit follows the body within 1.5 px.
     */
    @Test
    void aWormWhoseHeadLiesOnItsBodyIsFollowedFromTheFrameBefore() {
        double[] before = chain(40, 30, 0, k -> 0.04 + 0.29 / (1 + Math.exp(k - 12.0)));
        double[] truth = chain(40, 30, 0, k -> 0.04 + 0.31 / (1 + Math.exp(k - 12.0)));
        BinaryImage img = draw(truth, profile(), 160, 140);
        PoseFit.Result r = new PoseFit(PoseFit.Settings.standard()).apply(img, 0, 0, before, new PoseFit.Body(LENGTH, profile()));
        double[] e = errors(r.nodesXY(), truth);
        assertTrue(median(e) < 1.5, "median error " + median(e));
        assertTrue(r.residual() < 0.1, "residual " + r.residual());
    }

    /** A round blob is no worm: the best chain leaves much of it unexplained, and the residual says so. */
    @Test
    void aBlobThatIsNoWormLeavesAHighResidual() {
        boolean[] set = new boolean[120 * 120];
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 120; x++) {
                set[y * 120 + x] = Math.hypot(x - 60, y - 60) <= 35;
            }
        }
        double[] start = chain(10, 60, 0, k -> 0);
        PoseFit.Result r = new PoseFit(PoseFit.Settings.standard()).apply(BinaryImage.of(120, 120, set), 0, 0, start,
                new PoseFit.Body(LENGTH, profile()));
        double limit = AnalyzerConfig.loader().load(null, java.util.List.of()).coils().maxResidual();
        assertTrue(r.residual() > limit, "residual " + r.residual() + " within the limit " + limit);
    }

    /**
     * Agar a coil encloses, too small for the loop check, is filled into the silhouette: told the
     * worm's own pixels, the fit leaves the filled patch uncovered and stays on the body within a
     * pixel; told only the filled silhouette, it is pulled towards the patch.
     */
    @Test
    void aFilledPatchThatIsNotTheWormsOwnNeedNotBeCovered() {
        double[] truth = chain(30, 40, 0.1, k -> 0.1 * Math.sin(2 * Math.PI * k / N));
        BinaryImage own = draw(truth, profile(), 180, 120);
        boolean[] set = new boolean[180 * 120];
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 180; x++) {
                set[y * 180 + x] = own.get(x, y) || Math.hypot(x - 90, y - (lineY(truth, 90) + HALF + 6)) <= 7;
            }
        }
        BinaryImage filled = BinaryImage.of(180, 120, set);
        PoseFit fit = new PoseFit(PoseFit.Settings.standard());
        PoseFit.Body body = new PoseFit.Body(LENGTH, profile());
        PoseFit.Result toldFit = fit.apply(filled, own, 0, 0, truth, body);
        PoseFit.Result blindFit = fit.apply(filled, 0, 0, truth, body);
        double told = Arrays.stream(errors(toldFit.nodesXY(), truth)).max().getAsDouble();
        double blind = Arrays.stream(errors(blindFit.nodesXY(), truth)).max().getAsDouble();
        assertTrue(told < 1, "told the own pixels, largest error " + told);
        assertTrue(toldFit.residual() < 0.1, "residual " + toldFit.residual());
        assertTrue(blind > HALF / 2, "told only the filled silhouette, largest error " + blind);
    }

    /** The y of the chain {@code nodes} where it crosses x (linear between nodes). */
    private static double lineY(double[] nodes, double x) {
        for (int k = 0; k < N; k++) {
            double x0 = nodes[2 * k];
            double x1 = nodes[2 * k + 2];
            if ((x0 - x) * (x1 - x) <= 0 && x0 != x1) {
                return nodes[2 * k + 1] + (x - x0) / (x1 - x0) * (nodes[2 * k + 3] - nodes[2 * k + 1]);
            }
        }
        throw new IllegalArgumentException("the chain does not cross x = " + x);
    }

    /**
     * A start of the right shape 20 px along and 6 px across converges to a wrong pose; given a
     * second start near the truth, the fit keeps whichever ends at the lower cost, the right one.
     */
    @Test
    void ofSeveralStartsTheLeastCostPoseIsKept() {
        double[] truth = chain(30, 40, 0.2, k -> 0.12 * Math.sin(2 * Math.PI * k / N * 1.5));
        BinaryImage img = draw(truth, profile(), 180, 140);
        double[] near = chain(33, 37, 0.35, k -> 0.08 * Math.sin(2 * Math.PI * (k + 2) / N * 1.5));
        PoseFit fit = new PoseFit(PoseFit.Settings.standard());
        PoseFit.Body body = new PoseFit.Body(LENGTH, profile());
        double[] far = chain(50, 46, 0.2, k -> 0.12 * Math.sin(2 * Math.PI * k / N * 1.5));
        double alone = median(errors(fit.apply(img, 0, 0, far, body).nodesXY(), truth));
        double both = median(errors(fit.apply(img, img, 0, 0, far, body, near).nodesXY(), truth));
        assertTrue(alone > 3, "the far start alone ends " + alone + " px off");
        assertTrue(both < 1, "with the near start too, median error " + both);
    }

    /**
     * A light body core from a seventh of the way down to the tail, 3 px wide in a 10 px body: at
     * the thin tail it breaks through the outline, so it is a channel and not a hole, and no hole
     * filling closes it. Judged against the sealed silhouette, the true pose explains the frame
     * (a residual within the limit, not the core's third of the body on background) and the
     * silhouette is the whole body's.
     */
    @Test
    void aLightCoreOpenAtTheTailCountsAsBodyNotBackground() {
        double[] truth = chain(30, 40, 0.1, k -> 0.1 * Math.sin(2 * Math.PI * k / N));
        BinaryImage whole = draw(truth, profile(), 180, 120);
        boolean[] set = new boolean[180 * 120];
        int wholeArea = 0;
        int coreArea = 0;
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 180; x++) {
                double[] near = nearest(truth, x, y);
                boolean core = near[0] <= 1.6 && near[1] >= 1.0 / 7;
                set[y * 180 + x] = whole.get(x, y) && !core;
                wholeArea += whole.get(x, y) ? 1 : 0;
                coreArea += whole.get(x, y) && core ? 1 : 0;
            }
        }
        BinaryImage cored = BinaryImage.of(180, 120, set);
        assertTrue(coreArea > 0.2 * wholeArea, "the core is " + coreArea + " of " + wholeArea + " px");
        PoseFit.Result r = new PoseFit(PoseFit.Settings.standard()).apply(cored, 0, 0, truth, new PoseFit.Body(LENGTH, profile()));
        double limit = AnalyzerConfig.loader().load(null, java.util.List.of()).coils().maxResidual();
        assertTrue(r.residual() <= limit, "residual " + r.residual() + " above the limit " + limit);
        assertTrue(r.silhouetteAreaPx() >= 0.95 * wholeArea, "silhouette " + r.silhouetteAreaPx() + " of the body's " + wholeArea + " px");
        double[] e = errors(r.nodesXY(), truth);
        assertTrue(median(e) < 1.5, "median error " + median(e));
    }

    /** Distance from (x, y) to the chain {@code nodes} and the arc fraction of the nearest point. */
    private static double[] nearest(double[] nodes, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        double arc = 0;
        for (int k = 0; k < N; k++) {
            double ax = nodes[2 * k];
            double ay = nodes[2 * k + 1];
            double vx = nodes[2 * k + 2] - ax;
            double vy = nodes[2 * k + 3] - ay;
            double t = Math.max(0, Math.min(1, ((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy)));
            double d = Math.hypot(x - ax - t * vx, y - ay - t * vy);
            if (d < best) {
                best = d;
                arc = (k + t) / N;
            }
        }
        return new double[] {best, arc};
    }
}
