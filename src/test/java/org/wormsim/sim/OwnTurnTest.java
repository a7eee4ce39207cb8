package org.wormsim.sim;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.wormsim.features.Posture;
import org.wormsim.features.TurnEvent;
import org.wormsim.features.TurnEvents;
import org.wormsim.features.TurnKind;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * A turn of the worm's own ({@code cpg.omegaTurns}) on the crawling preset: the body closes into an
 * omega that the turn-event code finds, bends far deeper than any crawling bend, and the worm leaves
 * it heading at least 90° away from where it came. Measured here with plain geometry: the bend depth
 * is the largest angle the line's direction turns through along any stretch of it, the heading the
 * direction of the centroid's displacement over 4 s (two wave periods, so the sideways wiggle
 * cancels), before the turn starts and after it has passed the tail. docs/MODEL.md §4 ("Turns")
 * gives the figures.
 */
class OwnTurnTest {
    /** A turn started at {@code startS}, run to 14 s past it (the turn has left the tail by +8 s). */
    private static SkeletonSeries turnAt(double startS, String... more) {
        List<String> sets = new ArrayList<>(List.of("cpg.omegaTurns=[" + startS + "]"));
        sets.addAll(List.of(more));
        WormConfig c = ModelConfigs.loader().load("n2-agar", null, sets);
        return MeasuredRun.run(c, new MeasuredRun.Plan(startS + 14, 0.001, 25, 0)).measured();
    }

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
        Posture p = Posture.of(f.spine());
        return new double[] {p.cx(), p.cy()};
    }

    private static double headingDeg(SkeletonSeries s, double from, double to) {
        double[] a = centroid(s, from);
        double[] b = centroid(s, to);
        return Math.toDegrees(Math.atan2(b[1] - a[1], b[0] - a[0]));
    }

    /** |heading over 4 s after the turn has passed the tail − heading over the 4 s before it|, degrees. */
    private static double reorientationDeg(SkeletonSeries s, double startS) {
        return Math.abs(Math.IEEEremainder(headingDeg(s, startS + 9, startS + 13) - headingDeg(s, startS - 4, startS), 360));
    }

    private static double maxDepth(SkeletonSeries s, double from, double to) {
        return s.frames().stream().filter(f -> f.timeS() >= from && f.timeS() < to)
                .mapToDouble(f -> depthDeg(f.spine())).max().orElseThrow();
    }

    private static boolean omegaWithin4s(List<TurnEvent> events, double startS) {
        return events.stream().anyMatch(e -> e.kind() == TurnKind.OMEGA && e.startS() >= startS && e.startS() <= startS + 4);
    }

    @Test
    void aTurnOfItsOwnClosesIntoAnOmegaAndLeavesHeadingAtLeast90DegreesAway() {
        SkeletonSeries s = turnAt(10);
        List<TurnEvent> events = TurnEvents.detect(s);
        double crawl = maxDepth(s, 4, 10);
        double turn = maxDepth(s, 10, 18);
        double turned = reorientationDeg(s, 10);
        double crawlTurned = Math.abs(Math.IEEEremainder(headingDeg(s, 6, 10) - headingDeg(s, 2, 6), 360));
        System.out.printf(Locale.ROOT, "n2-agar, cpg.omegaTurns=[10]: turn events %s; bend depth %.0f° (crawling up to %.0f°);"
                + " heading turned %.1f° across the turn, %.1f° over 4 s of crawling%n", events, turn, crawl, turned, crawlTurned);
        assertTrue(omegaWithin4s(events, 10), "an omega starting between 10 and 14 s: " + events);
        assertTrue(turn > 1.5 * crawl, "turn " + turn + "°, crawling " + crawl + "°");
        assertTrue(turned >= 90, "turned " + turned + "°");
        assertTrue(crawlTurned < 20, "crawling alone turned " + crawlTurned + "°");
    }

    /** Of eight turns of {@code durationS} started over one wave period, how many close and how many turn the worm away. */
    private static int[] overOnePeriod(double durationS, StringBuilder report) {
        double periodS = ModelConfigs.loader().load("n2-agar", null, List.of()).cpg().periodS();
        int closed = 0;
        int away = 0;
        for (int i = 0; i < 8; i++) {
            double start = 10 + i * periodS / 8;
            SkeletonSeries s = turnAt(start, "cpg.turn.durationS=" + durationS);
            boolean omega = omegaWithin4s(TurnEvents.detect(s), start);
            double turned = reorientationDeg(s, start);
            closed += omega ? 1 : 0;
            away += turned >= 90 ? 1 : 0;
            report.append(String.format(Locale.ROOT, " %.2f s: %s %.0f°;", start, omega ? "omega" : "no omega", turned));
        }
        return new int[] {closed, away};
    }

    /**
     * The wave is at a different phase at each start; the turn must not depend on catching it at one.
     * The default duration is what makes it so: half as long, the turn closes at fewer phases.
     */
    @Test
    void aTurnStartedAtAnyPhaseOfTheWaveClosesAndTurnsTheWormAway() {
        StringBuilder report = new StringBuilder();
        int[] full = overOnePeriod(ModelConfigs.loader().load("n2-agar", null, List.of()).cpg().turn().durationS(), report);
        StringBuilder shortReport = new StringBuilder();
        int[] half = overOnePeriod(ModelConfigs.loader().load("n2-agar", null, List.of()).cpg().turn().durationS() / 2, shortReport);
        System.out.println("n2-agar, a turn at eight phases of the wave:" + report);
        System.out.println("n2-agar, a turn of half the duration at the same phases:" + shortReport);
        assertTrue(full[0] == 8 && full[1] == 8, report.toString());
        assertTrue(half[0] < 8, shortReport.toString());
    }

    /**
     * The muscle law is what limits a turn (docs/MODEL.md §4): at the paper's balance bend of a fully
     * active pair, π/10 instead of the fitted one, no joint bends beyond ≈ 0.31 rad and the same turn
     * does not close.
     */
    @Test
    void atThePapersBalanceBendTheSameTurnDoesNotClose() {
        SkeletonSeries s = turnAt(10, "muscles.thetaMaxRad=" + Math.PI / 10);
        List<TurnEvent> events = TurnEvents.detect(s);
        System.out.printf(Locale.ROOT, "n2-agar with muscles.thetaMaxRad=π/10: turn events %s, bend depth %.0f°%n", events,
                maxDepth(s, 10, 18));
        assertTrue(events.isEmpty(), "at π/10 no turn event: " + events);
    }
}
