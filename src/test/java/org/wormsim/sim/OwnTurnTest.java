package org.wormsim.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * A turn of the worm's own ({@code cpg.omegaTurns}) on the crawling preset: the body bends far
 * deeper than any crawling bend of the same run and leaves on a new heading, turned far more than
 * crawling alone turns it. Measured here from the skeletons with plain geometry: the bend depth is
 * the largest angle the line's direction turns through along any stretch of it, the heading the
 * direction of the centroid's displacement over 4 s. docs/MODEL.md §4 ("Turns") gives the figures
 * and why the turn is no closed omega.
 */
class OwnTurnTest {
    private static double depthDeg(Spine s) {
        int n = s.size();
        double[] h = new double[n - 1];
        for (int i = 0; i + 1 < n; i++) {
            h[i] = Math.atan2(s.y(i + 1) - s.y(i), s.x(i + 1) - s.x(i));
        }
        double best = 0;
        for (int i = 0; i + 1 < h.length; i++) {
            double sum = 0;
            for (int j = i; j + 1 < h.length; j++) {
                sum += Math.IEEEremainder(h[j + 1] - h[j], 2 * Math.PI);
                best = Math.max(best, Math.abs(sum));
            }
        }
        return Math.toDegrees(best);
    }

    private static double[] centroid(SkeletonSeries s, double t) {
        SkeletonFrame f = s.frames().stream().min((a, b) -> Double.compare(Math.abs(a.timeS() - t), Math.abs(b.timeS() - t)))
                .orElseThrow();
        org.wormsim.features.Posture p = org.wormsim.features.Posture.of(f.spine());
        return new double[] {p.cx(), p.cy()};
    }

    private static double headingDeg(SkeletonSeries s, double from, double to) {
        double[] a = centroid(s, from);
        double[] b = centroid(s, to);
        return Math.toDegrees(Math.atan2(b[1] - a[1], b[0] - a[0]));
    }

    private static double maxDepth(SkeletonSeries s, double from, double to) {
        return s.frames().stream().filter(f -> f.timeS() >= from && f.timeS() < to)
                .mapToDouble(f -> depthDeg(f.spine())).max().orElseThrow();
    }

    @Test
    void aTurnOfItsOwnBendsDeeperThanCrawlingAndLeavesOnANewHeading() {
        WormConfig c = ModelConfigs.loader().load("n2-agar", null, List.of("cpg.omegaTurns=[10]"));
        SkeletonSeries s = MeasuredRun.run(c, new MeasuredRun.Plan(22, 0.001, 25, 0)).measured();
        double crawl = maxDepth(s, 4, 10);
        double turn = maxDepth(s, 10, 16);
        double crawlTurned = Math.abs(Math.IEEEremainder(headingDeg(s, 6, 10) - headingDeg(s, 2, 6), 360));
        double turned = Math.abs(Math.IEEEremainder(headingDeg(s, 16, 20) - headingDeg(s, 6, 10), 360));
        System.out.printf("n2-agar, cpg.omegaTurns=[10]: bend depth %.0f° (crawling up to %.0f°); heading turned"
                + " %.1f° across the turn, %.1f° over 4 s of crawling%n", turn, crawl, turned, crawlTurned);
        assertTrue(turn > 1.5 * crawl, "turn " + turn + "°, crawling " + crawl + "°");
        assertTrue(turned > 3 * crawlTurned, "turned " + turned + "°, crawling " + crawlTurned + "°");
    }

    /**
     * The muscle law is what stops the turn closing (docs/MODEL.md §4): with a fully active pair
     * balancing at 0.5 rad instead of π/10, the same turn closes into an omega that the turn-event
     * code finds, but the crawl bends deeper too, so the preset's fit to S1's crawl would no longer hold.
     */
    @Test
    void withALargerBalanceBendTheTurnClosesIntoAnOmegaAndTheCrawlDeepens() {
        WormConfig paper = ModelConfigs.loader().load("n2-agar", null, List.of("cpg.omegaTurns=[10]"));
        WormConfig strong = ModelConfigs.loader().load("n2-agar", null, List.of("cpg.omegaTurns=[10]", "muscles.thetaMaxRad=0.5"));
        SkeletonSeries a = MeasuredRun.run(paper, new MeasuredRun.Plan(22, 0.001, 25, 0)).measured();
        SkeletonSeries b = MeasuredRun.run(strong, new MeasuredRun.Plan(22, 0.001, 25, 0)).measured();
        List<org.wormsim.features.TurnEvent> none = org.wormsim.features.TurnEvents.detect(a);
        List<org.wormsim.features.TurnEvent> turns = org.wormsim.features.TurnEvents.detect(b);
        double crawlA = maxDepth(a, 4, 10);
        double crawlB = maxDepth(b, 4, 10);
        System.out.printf("n2-agar with muscles.thetaMaxRad=0.5: turn events %s; crawling bends up to %.0f° (%.0f° at π/10)%n",
                turns, crawlB, crawlA);
        assertTrue(none.isEmpty(), "at π/10 no turn event: " + none);
        assertTrue(turns.stream().anyMatch(e -> e.kind() == org.wormsim.features.TurnKind.OMEGA && e.startS() >= 10
                && e.startS() <= 14), "an omega between 10 and 14 s: " + turns);
        assertTrue(crawlB > 1.2 * crawlA, "crawl " + crawlB + "° against " + crawlA + "°");
    }
}
