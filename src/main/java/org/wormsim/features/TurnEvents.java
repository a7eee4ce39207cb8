package org.wormsim.features;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Finds turn events in a skeleton series (docs/FEATURES.md, "Turn events"): the deep
 * reorientations of Broekmans, Rodgers, Ryu &amp; Stephens (eLife 5:e17227, 2016), in which the body
 * closes on itself (omega turns, Ω-shaped postures) or the head crosses over the body (delta turns,
 * δ-shaped postures, larger than an Ω). Their posture-space classification is not used; each frame
 * with a centre line (ok or coiled) is judged by its geometry, in body lengths L (the clip's median
 * line length):
 * <ol>
 * <li>a frame is in contact when a point of the head (its anterior {@code headBodyLengths}) lies
 * within {@code contactBodyLengths} L of the centre line at least {@code contactMinArcBodyLengths}
 * of its length further along (this takes in head touching tail), or when the head crosses over the
 * body: the line crosses itself between {@code crossingMinArcBodyLengths} and
 * {@code crossingMaxArcBodyLengths} L from the tip, closing a loop of at most
 * {@code crossingMaxLoopBodyLengths} L (a crossing frame); a frame without a line whose status
 * says the body is coiled or touches itself ({@code loop}, {@code unresolved}) is in contact too,
 * with nothing more known, and so are a {@code too_short} one and one whose line crosses itself
 * otherwise (a delta's loop running down the body, the tail folded over it, the ends overlapping),
 * but those two alone are no evidence;</li>
 * <li>an event is a run of frames in contact; the frames between two of them are bridged when
 * those with a line last at most {@code maxGapS} and all of them at most {@code maxLinelessGapS}
 * (so frames without a line, e.g. the worm lost, interrupt an event only when long); an event
 * lasting less than {@code minEventS}, or shown only by too_short or self-crossing frames, is
 * dropped;</li>
 * <li>it is a delta turn when its crossing frames last at least {@code minCrossingS}, otherwise an
 * omega turn;</li>
 * <li>its reorientation is the heading of travel after it minus that before it: each the direction
 * of the centroid's displacement from the first to the last frame with a line out of contact within
 * {@code headingWindowS} before its first frame (after its last one); NaN unless those frames span
 * at least half the window and the centroid moved at least {@code minTravelBodyLengths} L, so NaN
 * where the clip starts or ends inside the window or the turn;</li>
 * <li>its bend depth is the largest angle through which the line's direction turns along any
 * stretch of the body, over its frames with a line ({@link SelfContact#maxTurningRad}), degrees; NaN
 * when none has a line.</li>
 * </ol>
 * Centroid-only series and lines of fewer than three points have no turns. Pure computation; written
 * by hand (no library implements these definitions).
 */
public final class TurnEvents {
    private static final double EPS = 1e-9;

    /** Statuses saying the body is coiled or touches itself where there is no line to show it. */
    private static final Set<FrameStatus> FOLDED = EnumSet.of(FrameStatus.LOOP, FrameStatus.UNRESOLVED);

    /**
     * What a frame shows: no line, a line apart, the head touching or crossing over the body, the line
     * crossing itself elsewhere, a coil without a line, a line too short to use (the head lost on the
     * body, or a poor silhouette).
     */
    private enum Contact {
        NO_LINE, APART, TOUCH, CROSS, SELF, FOLDED, SHORT;

        /** In contact: begins or continues an event. */
        boolean turn() {
            return this != NO_LINE && this != APART;
        }

        /** Evidence of a turn by itself; self-crossing and too_short frames only continue one. */
        boolean shows() {
            return this == TOUCH || this == CROSS || this == FOLDED;
        }

        boolean line() {
            return this == APART || this == TOUCH || this == CROSS || this == SELF;
        }
    }

    private TurnEvents() {
    }

    /** The turn events of {@code s} by the default thresholds, in time order. */
    public static List<TurnEvent> detect(SkeletonSeries s) {
        return detect(s, TurnThresholds.DEFAULT);
    }

    /**
     * The turn events of {@code s} at the defaults; with {@code travelKnown} false (a camera that
     * follows the worm, {@link MotionSource#BODY_WAVE}) their reorientation is NaN, the centroid's
     * displacement saying nothing of the heading of travel.
     */
    public static List<TurnEvent> detect(SkeletonSeries s, boolean travelKnown) {
        return detect(s, TurnThresholds.DEFAULT, travelKnown);
    }

    /** The turn events of {@code s} judged by {@code th}, in time order. */
    public static List<TurnEvent> detect(SkeletonSeries s, TurnThresholds th) {
        return detect(s, th, true);
    }

    private static List<TurnEvent> detect(SkeletonSeries s, TurnThresholds th, boolean travelKnown) {
        if (s.centroidOnly() || s.points() < 3) {
            return List.of();
        }
        List<SkeletonFrame> in = s.frames();
        int n = in.size();
        double[] t = new double[n];
        double[] length = new double[n];
        double[] cx = new double[n];
        double[] cy = new double[n];
        Arrays.fill(length, Double.NaN);
        Arrays.fill(cx, Double.NaN);
        Arrays.fill(cy, Double.NaN);
        for (int i = 0; i < n; i++) {
            SkeletonFrame f = in.get(i);
            t[i] = f.timeS();
            if (f.hasLine()) {
                Posture p = Posture.of(f.spine());
                length[i] = p.length();
                cx[i] = travelKnown ? p.cx() : Double.NaN;
                cy[i] = travelKnown ? p.cy() : Double.NaN;
            }
        }
        double len = median(length);
        if (!(len > 0)) {
            return List.of();
        }
        Contact[] c = new Contact[n];
        for (int i = 0; i < n; i++) {
            c[i] = contact(in.get(i), len, th);
        }
        double frame = frameInterval(t, s.fps());
        List<TurnEvent> out = new ArrayList<>();
        int i = next(c, 0);
        while (i < n) {
            int end = i;
            int j = next(c, end + 1);
            while (j < n && bridged(c, t, end, j, frame, th)) {
                end = j;
                j = next(c, end + 1);
            }
            TurnEvent e = event(in, c, t, cx, cy, len, i, end, frame, th);
            if (e != null && e.durationS() >= th.minEventS() - EPS) {
                out.add(e);
            }
            i = j;
        }
        return List.copyOf(out);
    }

    private static Contact contact(SkeletonFrame f, double len, TurnThresholds th) {
        if (FOLDED.contains(f.status())) {
            return Contact.FOLDED;
        }
        if (f.status() == FrameStatus.TOO_SHORT) {
            return Contact.SHORT;
        }
        if (!f.hasLine() || f.spine().size() < 3) {
            return Contact.NO_LINE;
        }
        Spine sp = f.spine();
        if (SelfContact.headCrossingLoop(sp, th.crossingMinArcBodyLengths(), th.crossingMaxArcBodyLengths())
                <= th.crossingMaxLoopBodyLengths()) {
            return Contact.CROSS;
        }
        if (SelfContact.headToBody(sp, th.headBodyLengths(), th.contactMinArcBodyLengths())
                <= th.contactBodyLengths() * len) {
            return Contact.TOUCH;
        }
        return Double.isNaN(SelfContact.headCrossingLoop(sp, 0, 1)) ? Contact.APART : Contact.SELF;
    }

    /** The first frame at or after {@code from} in contact, or the frame count. */
    private static int next(Contact[] c, int from) {
        int i = from;
        while (i < c.length && !c[i].turn()) {
            i++;
        }
        return i;
    }

    /** Whether the frames strictly between contact frames {@code a} and {@code b} are bridged. */
    private static boolean bridged(Contact[] c, double[] t, int a, int b, double frame, TurnThresholds th) {
        int withLine = 0;
        for (int k = a + 1; k < b; k++) {
            withLine += c[k] == Contact.APART ? 1 : 0;
        }
        return withLine * frame <= th.maxGapS() + EPS && t[b] - t[a] - frame <= th.maxLinelessGapS() + EPS;
    }

    /** The event of contact frames {@code a} … {@code b}; null when only too_short or self-crossing frames show it. */
    private static TurnEvent event(List<SkeletonFrame> in, Contact[] c, double[] t, double[] cx, double[] cy,
            double len, int a, int b, double frame, TurnThresholds th) {
        int crossing = 0;
        boolean shown = false;
        double depth = Double.NaN;
        for (int k = a; k <= b; k++) {
            crossing += c[k] == Contact.CROSS ? 1 : 0;
            shown |= c[k].shows();
            if (c[k].line()) {
                double v = Math.toDegrees(SelfContact.maxTurningRad(in.get(k).spine()));
                depth = Double.isNaN(depth) || v > depth ? v : depth;
            }
        }
        if (!shown) {
            return null;
        }
        TurnKind kind = crossing * frame >= th.minCrossingS() - EPS ? TurnKind.DELTA : TurnKind.OMEGA;
        double before = heading(c, t, cx, cy, len, a - 1, -1, t[a] - th.headingWindowS(), th);
        double after = heading(c, t, cx, cy, len, b + 1, 1, t[b] + th.headingWindowS(), th);
        double turn = Math.toDegrees(wrap(after - before));
        return new TurnEvent(kind, in.get(a).index(), in.get(b).index(), t[a], t[b] + frame, turn, depth);
    }

    /**
     * The direction (rad) of the centroid's displacement over the frames with a line out of contact
     * from {@code from} stepping by {@code step} while within {@code limit} s; NaN when they span less
     * than half the window or move less than the least travel.
     */
    private static double heading(Contact[] c, double[] t, double[] cx, double[] cy, double len, int from, int step,
            double limit, TurnThresholds th) {
        int first = -1; // the window's frame nearest the event
        int last = -1; // and farthest from it
        for (int k = from; k >= 0 && k < c.length && (step < 0 ? t[k] >= limit - EPS : t[k] <= limit + EPS);
                k += step) {
            if (c[k] == Contact.APART) {
                first = first < 0 ? k : first;
                last = k;
            }
        }
        if (first < 0 || Math.abs(t[last] - t[first]) < 0.5 * th.headingWindowS() - EPS) {
            return Double.NaN;
        }
        double dx = (cx[last] - cx[first]) * step;
        double dy = (cy[last] - cy[first]) * step;
        return Math.hypot(dx, dy) >= th.minTravelBodyLengths() * len && Math.hypot(dx, dy) > 0 ? Math.atan2(dy, dx)
                : Double.NaN;
    }

    /** {@code a} wrapped into (−π, π]; NaN stays NaN. */
    private static double wrap(double a) {
        double w = Math.IEEEremainder(a, 2 * Math.PI);
        return w <= -Math.PI ? w + 2 * Math.PI : w;
    }

    /** Median time between consecutive frames, or 1/fps for fewer than two frames. */
    private static double frameInterval(double[] t, double fps) {
        if (t.length < 2) {
            return 1 / fps;
        }
        double[] d = new double[t.length - 1];
        for (int i = 1; i < t.length; i++) {
            d[i - 1] = t[i] - t[i - 1];
        }
        return median(d);
    }

    /** Median of the finite entries, NaN when there are none. */
    private static double median(double[] x) {
        return Stats.of(x).median();
    }
}
