package org.wormsim.headtag;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

/**
 * Orders each frame's centre line head → tail, starting from a head tag (docs/TAGGING.md). The one piece
 * of code that gives every path a head.
 * <p>
 * The reference is the head position last decided, starting with the tag's position. For each
 * frame with a path, d₁ and d₂ are the distances from the reference to the path's two ends; the
 * nearer end is the head, provided the decision is clear:
 * <ul>
 * <li>d_near ≤ {@code maxJump} · L (L the path's length): the largest jump the head may make
 *     since the reference was set — across a gap of frames without a path as well as between
 *     consecutive frames; default {@value #DEFAULT_MAX_JUMP} body lengths;</li>
 * <li>d_near ≤ {@code ratio} · d_far: one end is clearly nearer; default {@value #DEFAULT_RATIO}.</li>
 * </ul>
 * A clear frame is oriented and becomes the new reference; it is {@link Decision#TRACKED} when
 * the frame before it was clear too, otherwise {@link Decision#REACQUIRED}. A frame that is not
 * clear is {@link Decision#UNDECIDED}: its status becomes {@link FrameStatus#HEAD_UNKNOWN} and
 * the reference stays where it was, so later frames re-acquire against the last known head.
 * Tracking runs forward from the tag's frame to the end and backward from it to the start.
 * Coiled frames (a fitted centre line, {@link FrameStatus#COILED}) are frames with a path like ok
 * ones, but in a coil head and tail may lie together, where proximity cannot tell them apart. The
 * pose fit writes a coil in the end order of the clean frame before it, so a coiled frame takes
 * the end order of the frame decided before it (across the coil's unresolved frames too), and
 * keeps its status. Whether the end that leaves a coil is the end that entered it rests on the
 * fit, which can lose the ends' identity in a closed coil; so a new run starts at the first frame
 * after a coil, for {@link RunCheck} to judge on its own, unless in every frame of the coil
 * proximity was clear and chose the fit's end order (the ends stayed apart, as in an open bend:
 * nothing there could have swapped them). Refitted frames ({@link FrameStatus#REFITTED}, a clean
 * path with a thin end, fitted) are no coil and are decided like ok ones.
 * <p>
 * Proximity cannot carry the head through a long gap in which the worm may coil and uncoil (head
 * and tail can swap places), so the oriented frames are grouped into <em>runs</em>: a new run
 * starts wherever more than {@code maxGapS} (default {@value #DEFAULT_MAX_GAP_S} s) passed since
 * the last oriented frame. {@link RunCheck} can then test each run on its own.
 */
public final class HeadTracker {
    public static final double DEFAULT_MAX_JUMP = 0.3;
    public static final double DEFAULT_RATIO = 0.5;
    public static final double DEFAULT_MAX_GAP_S = 1.0;

    /** What tracking made of one frame. */
    public enum Decision {
        /** Oriented; the previous frame was oriented too. */
        TRACKED,
        /** Oriented after frames without a path or undecided frames (or at the tag). */
        REACQUIRED,
        /** Has a path but neither end is clearly the head. */
        UNDECIDED,
        /** Has no path. */
        NO_PATH,
        /** Oriented by proximity, then turned round by {@link RunCheck}. */
        REORIENTED
    }

    /**
     * Oriented frames that proximity linked without a long gap.
     *
     * @param from first frame position in the list
     * @param to last frame position, inclusive
     * @param tagged whether the run holds the tagged frame (its orientation is the tag's)
     */
    public record Run(int from, int to, boolean tagged) {
    }

    /**
     * Frames in input order with paths head first (undecided ones without a path), and the
     * decision for each.
     */
    public record Result(List<CentreLineFrame> frames, List<Decision> decisions, List<Run> runs) {
        public Result {
            frames = List.copyOf(frames);
            decisions = List.copyOf(decisions);
            runs = List.copyOf(runs);
        }

        public long count(Decision d) {
            return decisions.stream().filter(x -> x == d).count();
        }
    }

    private final double maxJump;
    private final double ratio;
    private final double maxGapS;

    public HeadTracker() {
        this(DEFAULT_MAX_JUMP, DEFAULT_RATIO, DEFAULT_MAX_GAP_S);
    }

    /**
     * @param maxJump largest head jump, body lengths, &gt; 0
     * @param ratio largest d_near / d_far for a clear decision, in (0, 1]
     * @param maxGapS longest time between oriented frames within one run, s, &gt; 0
     */
    public HeadTracker(double maxJump, double ratio, double maxGapS) {
        if (!(maxJump > 0) || !(ratio > 0 && ratio <= 1) || !(maxGapS > 0)) {
            throw new IllegalArgumentException("need maxJump > 0, ratio in (0, 1] and maxGapS > 0");
        }
        this.maxJump = maxJump;
        this.ratio = ratio;
        this.maxGapS = maxGapS;
    }

    /** Orients {@code frames} from {@code tag}. */
    public Result track(List<CentreLineFrame> frames, HeadTag tag) {
        int n = frames.size();
        CentreLineFrame[] out = new CentreLineFrame[n];
        Decision[] dec = new Decision[n];
        boolean[] atRisk = new boolean[n];
        int start = 0;
        while (start < n && frames.get(start).index() < tag.frame()) {
            start++;
        }
        double[] head = {tag.xPx(), tag.yPx()};
        boolean clear = false;
        int decided = -1;
        for (int i = start; i < n; i++) {
            int j = clear && i > start ? i - 1 : acrossUnresolved(frames, decided, i);
            clear = step(frames.get(i), head, j, frames, clear, out, dec, atRisk, i);
            decided = clear ? i : decided;
        }
        head = new double[] {tag.xPx(), tag.yPx()};
        clear = false;
        decided = start < n && (dec[start] == Decision.TRACKED || dec[start] == Decision.REACQUIRED) ? start : -1;
        for (int i = start - 1; i >= 0; i--) {
            int j = clear && i < start - 1 ? i + 1 : acrossUnresolved(frames, decided, i);
            clear = step(frames.get(i), head, j, frames, clear, out, dec, atRisk, i);
            decided = clear ? i : decided;
        }
        List<CentreLineFrame> oriented = Arrays.asList(out);
        return new Result(oriented, Arrays.asList(dec), runs(oriented, atRisk, start));
    }

    /**
     * Runs of oriented frames split where more than maxGapS passed between oriented frames, and
     * after a coil with a frame at risk.
     */
    private List<Run> runs(List<CentreLineFrame> f, boolean[] atRisk, int tagPos) {
        List<Run> runs = new ArrayList<>();
        int from = -1;
        int prev = -1;
        boolean risk = false;
        for (int i = 0; i <= f.size(); i++) {
            boolean line = i < f.size() && f.get(i).hasLine();
            boolean coiled = i < f.size() && (f.get(i).status() == FrameStatus.COILED || f.get(i).status() == FrameStatus.UNRESOLVED);
            boolean afterCoil = line && from >= 0 && risk && f.get(prev).status() == FrameStatus.COILED
                    && f.get(i).status() != FrameStatus.COILED;
            risk = coiled && (risk || atRisk[i] || f.get(i).status() == FrameStatus.UNRESOLVED);
            if (line && from >= 0 && (afterCoil || f.get(i).timeS() - f.get(prev).timeS() > maxGapS)) {
                runs.add(new Run(from, prev, contains(f, from, prev, tagPos)));
                from = -1;
            }
            if (line) {
                from = from < 0 ? i : from;
                prev = i;
            }
            if (i == f.size() && from >= 0) {
                runs.add(new Run(from, prev, contains(f, from, prev, tagPos)));
            }
        }
        return Collections.unmodifiableList(runs);
    }

    /** Whether the tag (first frame at or after the tag's index, position tagPos) falls in from … to. */
    private static boolean contains(List<CentreLineFrame> f, int from, int to, int tagPos) {
        int t = tagPos;
        while (t < f.size() && !f.get(t).hasLine()) {
            t++;
        }
        return t >= from && t <= to;
    }

    /**
     * The position of frame {@code decided} (the last frame decided, or -1) when frame {@code i} is
     * coiled and only {@code unresolved} frames of the same coil lie between them: the pose fit
     * carries the coil's end order across the frames it rejects. Else -1.
     */
    private static int acrossUnresolved(List<CentreLineFrame> frames, int decided, int i) {
        if (decided < 0 || frames.get(i).status() != FrameStatus.COILED) {
            return -1;
        }
        int step = decided < i ? 1 : -1;
        for (int k = decided + step; k != i; k += step) {
            if (frames.get(k).status() != FrameStatus.UNRESOLVED) {
                return -1;
            }
        }
        return decided;
    }

    /**
     * Decides frame i against {@code head} (updated in place); returns whether it was clear. A
     * coiled frame, where head and tail may lie together, keeps the end order of the frame at
     * position {@code j} (-1 for none), decided just before it or before the coil's unresolved
     * frames: the pose fit writes a coil in the end order of the clean frame before it. It is
     * marked {@code atRisk} unless proximity alone is clear and chooses the same order.
     */
    private boolean step(CentreLineFrame f, double[] head, int j, List<CentreLineFrame> frames, boolean prevClear,
            CentreLineFrame[] out, Decision[] dec, boolean[] atRisk, int i) {
        atRisk[i] = f.status() == FrameStatus.COILED;
        if (!f.hasLine()) {
            out[i] = f;
            dec[i] = Decision.NO_PATH;
            return false;
        }
        Spine p = f.pathPx();
        int last = p.size() - 1;
        double dFirst = Math.hypot(p.x(0) - head[0], p.y(0) - head[1]);
        double dLast = Math.hypot(p.x(last) - head[0], p.y(last) - head[1]);
        double near = Math.min(dFirst, dLast);
        boolean clear = near <= maxJump * p.length() && near <= ratio * Math.max(dFirst, dLast);
        CentreLineFrame prev = j < 0 ? null : frames.get(j);
        if (prev != null && prev.hasLine() && f.status() == FrameStatus.COILED) {
            boolean prevTurned = out[j].pathPx().x(0) != prev.pathPx().x(0) || out[j].pathPx().y(0) != prev.pathPx().y(0);
            out[i] = prevTurned ? f.reversed() : f;
            atRisk[i] = !clear || (dFirst <= dLast) == prevTurned;
            head[0] = out[i].pathPx().x(0);
            head[1] = out[i].pathPx().y(0);
            dec[i] = Decision.TRACKED;
            return true;
        }
        if (!clear) {
            out[i] = f.with(FrameStatus.HEAD_UNKNOWN, null);
            dec[i] = Decision.UNDECIDED;
            return false;
        }
        out[i] = dFirst <= dLast ? f : f.reversed();
        head[0] = out[i].pathPx().x(0);
        head[1] = out[i].pathPx().y(0);
        dec[i] = prevClear ? Decision.TRACKED : Decision.REACQUIRED;
        return true;
    }
}
