package org.wormsim.clip;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.PoseFit;
import org.wormsim.features.Stats;

/**
 * The worm's body as its last {@value #FRAMES} clean frames show it: the medians of their
 * centre-line length, half-width profile and silhouette area. The profile is made symmetric
 * (each sample averaged with its mirror), since which end is the head is not known yet. Against
 * it a clean path is checked for an end that runs along something much thinner than the worm
 * ({@link #thinEnd}).
 */
final class LearnedBody {
    /** Clean frames whose medians give the worm's length, profile and area. */
    static final int FRAMES = 50;
    /** Profile samples next to each tip that {@link #thinEnd} reads (the tip's own sample is left out). */
    static final int END_SAMPLES = 2;

    private final Deque<double[]> profiles = new ArrayDeque<>();
    private final Deque<Double> lengths = new ArrayDeque<>();
    private final Deque<Double> areas = new ArrayDeque<>();
    private PoseFit.Body body;
    /** Profile medians computed since the last {@link #learn}, NaN where not yet (a clean frame's check reads few). */
    private final double[] profileMedians = new double[FrameAnalysis.PROFILE];

    {
        Arrays.fill(profileMedians, Double.NaN);
    }

    /** Adds a clean frame, forgetting the oldest beyond {@value #FRAMES}. */
    void learn(FrameAnalysis a) {
        profiles.addLast(a.halfWidthsPx());
        lengths.addLast(a.pathPx().length());
        areas.addLast((double) a.mask().count());
        if (profiles.size() > FRAMES) {
            profiles.removeFirst();
            lengths.removeFirst();
            areas.removeFirst();
        }
        body = null;
        Arrays.fill(profileMedians, Double.NaN);
    }

    /** Whether a clean frame has been seen. */
    boolean known() {
        return !lengths.isEmpty();
    }

    /** The body from the recent clean frames, or null before the first. */
    PoseFit.Body body() {
        if (body == null && known()) {
            double[] prof = new double[FrameAnalysis.PROFILE];
            for (int j = 0; j < prof.length; j++) {
                prof[j] = profileMedian(j);
            }
            body = new PoseFit.Body(median(lengths), prof);
        }
        return body;
    }

    /** Sample j of the symmetric median profile (known() holds), px. */
    private double profileMedian(int j) {
        if (Double.isNaN(profileMedians[j])) {
            int k = FrameAnalysis.PROFILE;
            double[] column = new double[profiles.size()];
            int i = 0;
            for (double[] p : profiles) {
                column[i++] = (p[j] + p[k - 1 - j]) / 2;
            }
            profileMedians[j] = Stats.of(column).median();
        }
        return profileMedians[j];
    }

    /** The median silhouette area of the recent clean frames, px; 0 before the first. */
    double areaPx() {
        return known() ? median(areas) : 0;
    }

    /**
     * The thin end of a clean path whose half-widths are {@code halfWidthsPx} ({@link
     * FrameAnalysis#PROFILE} samples, tip to tip), or null: an end at which each of the {@value
     * #END_SAMPLES} samples next to the tip (arc fractions 1/24 and 2/24 from it; the tip's own
     * sample is left out) is thinner than {@code minOfBody} of the worm's own half-width there.
     * The path's end then runs along something narrower than the worm (a track in the agar,
     * debris), and the skeleton's end is not the worm's. The thin run goes on inward while the
     * samples stay that thin, up to half the path. Null before the first clean frame, or when
     * {@code minOfBody} is 0; when both ends are thin, the longer run.
     */
    ThinEnd thinEnd(double[] halfWidthsPx, double minOfBody) {
        if (!known() || minOfBody <= 0) {
            return null;
        }
        int k = halfWidthsPx.length;
        int first = 0;
        int last = 0;
        while (first < k / 2 && halfWidthsPx[first + 1] < minOfBody * profileMedian(first + 1)) {
            first++;
        }
        while (last < k / 2 && halfWidthsPx[k - 2 - last] < minOfBody * profileMedian(k - 2 - last)) {
            last++;
        }
        if (Math.max(first, last) < END_SAMPLES) {
            return null;
        }
        boolean atFirst = first >= last;
        return new ThinEnd(atFirst, ((atFirst ? first : last) + 0.5) / (k - 1));
    }

    private static double median(Deque<Double> v) {
        return Stats.of(v.stream().mapToDouble(Double::doubleValue).toArray()).median();
    }
}
