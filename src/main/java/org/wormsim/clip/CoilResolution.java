package org.wormsim.clip;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.PoseFit;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;
import org.wormsim.video.SourceFrame;

/**
 * Gives the frames the skeleton path leaves {@code loop} or {@code too_short} (a coil, the head on
 * the body) a centre line fitted to their silhouette ({@link PoseFit}), between the clean frames
 * around them; so too a clean path with an end thinner than the worm ({@link LearnedBody#thinEnd},
 * {@code coils.minEndWidthOfBody}: it runs along a track in the agar, not the worm; such a frame
 * is no closed coil, so its fit has no slid starts, and a stretch of them alone is fitted forward
 * only). A clean path one of whose ends moved from where the line of the frame before left it
 * too fast ({@code coils.maxEndSpeedLengthsPerS}) is fitted from that line and refitted when the
 * fit explains the silhouette better ({@link #checkedAgainst}). Frames wait from the first
 * unresolved one to the next clean frame (a clean path too long for the worm, {@link
 * #runsRound}, does not end them). Then they are
 * fitted backward in time from the clean frame after, and forward from the clean frame before;
 * each fit starts from the one before it in its direction, moved by the shift of the silhouette's
 * centroid and slid along its own line by the slide the worm's last clean frames showed ({@link
 * TrackSlide}), and is tried as well from that start slid {@value #SLIDE_OF_SEGMENT} of a segment
 * either way and, going forward, from the backward fit of its frame (in the end order nearer the
 * start). The least-cost pose wins: in a closed coil the chain slides round unseen into poses that
 * fit almost as well, and the other direction of time, near its own clean frame, often holds the
 * better one. The body's continuity through time so decides which branch continues where it
 * crosses itself. {@link Continuity} keeps the forward fits, in the end order of the clean frame
 * before, and turns the clean frame after to match. A fit whose residual exceeds {@code
 * coils.maxResidual}, or whose sealed silhouette ({@link PoseFit.Result#silhouetteAreaPx}) holds
 * less than {@code coils.minAreaOfBody} of the worm's area in its clean frames (only part of the
 * worm is there), is {@code unresolved}. The
 * worm's length, half-width profile and area are those of its last clean frames ({@link
 * LearnedBody}). Frames keep their
 * order; a coil longer than {@code coils.maxGapFrames}, or one whose waiting frames hold more than
 * {@value #MAX_WAITING_BYTES} bytes of pixels, is fitted forward only from there on, so memory
 * stays bounded. Without a clean frame before, only the backward fits run; a clip without any
 * clean frame keeps its verdicts.
 */
final class CoilResolution {
    /** How far the extra starts of each fit are slid along the body, in segments. */
    static final double SLIDE_OF_SEGMENT = 1.0 / 3;
    /** A clean path inside a coil longer than this fraction of the worm's length is fitted with the coil. */
    static final double LONGEST_OF_BODY = 1.3;
    /** Pixels of waiting frames held at most, bytes. */
    static final long MAX_WAITING_BYTES = 256L << 20;

    /** A frame in order, as it leaves: its source, its analysis (null when not decoded) and its verdict. */
    record Frame(SourceFrame source, FrameAnalysis analysis, CentreLineFrame line) {
    }

    /** Receives the frames in order. */
    @FunctionalInterface
    interface Downstream {
        void accept(Frame f) throws IOException;
    }

    private final AnalyzerConfig.Coils settings;
    private final Box roi;
    private final Downstream out;
    private final PoseFit fit;
    private final int n;
    private final List<Frame> waiting = new ArrayList<>();
    private long waitingBytes;
    private final LearnedBody worm = new LearnedBody();
    /** The last frame with a line before the waiting ones: its nodes and silhouette centroid, or null. */
    private Anchor before;
    private int coiled;
    private int fits;
    private long fitCpuNs;
    /** Frames fitted as coils (not thin-end refits), and the CPU time of their fits, ns. */
    private int coilFrames;
    private long coilCpuNs;
    /** Whether the clean frame that ended the last coil is turned round to keep the coil's end order. */
    private boolean flipAfterLine;
    private int unresolved;
    private int refitted;
    /** The waiting frames that are clean paths with a thin end, by frame index. */
    private final Set<Integer> thinFrames = new HashSet<>();

    private final TrackSlide track = new TrackSlide();
    private boolean lastWasClean;
    /** The line of the frame before, as it left (a clean frame's refitted line where it was refitted), or null, and its time, s. */
    private Anchor lastLine;
    private double lastLineTimeS;

    /**
     * @param settings the coils settings; when disabled, frames pass unchanged
     * @param roi the analysed region, full-frame px (the analyses' boxes are in its coordinates)
     */
    CoilResolution(AnalyzerConfig.Coils settings, Box roi, Downstream out) {
        this.settings = settings;
        this.roi = roi;
        this.out = out;
        this.fit = new PoseFit(PoseFit.Settings.standard(settings.maxResidual()));
        this.n = fit.settings().segments();
    }

    /**
     * What the pose fit did in one clip.
     *
     * @param coiled frames given a fitted line
     * @param refitted clean paths with a thin end, or an end that jumped, given a fitted line
     * @param unresolved frames whose best fit was rejected
     * @param fits fits run (a frame between two clean frames is fitted twice)
     * @param fitCpuNs CPU time of those fits, ns
     * @param coilFrames frames fitted as coils, kept or not (the rest were clean paths with a thin end)
     * @param coilCpuNs CPU time of the coil frames' fits, ns
     */
    record Summary(int coiled, int refitted, int unresolved, int fits, long fitCpuNs, int coilFrames, long coilCpuNs) {
        /**
         * E.g. {@code coils: 36 coiled, 0 unresolved (72 fits, 9.1 ms CPU a fit, 18.2 ms a coiled
         * frame)}, with {@code , 5 refitted for a thin or jumped end} after the coiled count and {@code , 2.3 ms
         * a refit} after the coiled frame's cost when there were such; empty when nothing was fitted.
         */
        String note() {
            if (fits == 0) {
                return "";
            }
            int thinFrames = coiled + refitted + unresolved - coilFrames;
            return String.format(java.util.Locale.ROOT, "coils: %d coiled%s, %d unresolved (%d fits, %.1f ms CPU a fit, %s%s)",
                    coiled, refitted == 0 ? "" : ", " + refitted + " refitted for a thin or jumped end", unresolved, fits,
                    fitCpuNs / 1e6 / fits, coilFrames == 0 ? "no coiled frame"
                            : String.format(java.util.Locale.ROOT, "%.1f ms a coiled frame", coilCpuNs / 1e6 / coilFrames),
                    thinFrames <= 0 ? "" : String.format(java.util.Locale.ROOT, ", %.1f ms a refit",
                            (fitCpuNs - coilCpuNs) / 1e6 / thinFrames));
        }

        /** The sum of this and {@code o}. */
        Summary plus(Summary o) {
            return new Summary(coiled + o.coiled, refitted + o.refitted, unresolved + o.unresolved, fits + o.fits,
                    fitCpuNs + o.fitCpuNs, coilFrames + o.coilFrames, coilCpuNs + o.coilCpuNs);
        }
    }

    Summary summary() {
        return new Summary(coiled, refitted, unresolved, fits, fitCpuNs, coilFrames, coilCpuNs);
    }

    /** Takes the next frame in order. */
    void accept(Frame f) throws IOException {
        if (!settings.enabled()) {
            out.accept(f);
            return;
        }
        FrameAnalysis a = f.analysis();
        ThinEnd thin = a != null && a.ok() ? worm.thinEnd(a.halfWidthsPx(), settings.minEndWidthOfBody()) : null;
        if (thin != null || a != null && a.ok() && !waiting.isEmpty() && runsRound(a)) {
            if (thin != null) {
                thinFrames.add(f.line().index());
            }
            a = new FrameAnalysis(FrameStatus.LOOP, null, a.maskBox(), a.mask(), thin == null ? null : thin.pixelsToCover(a, roi),
                    a.skeleton(), null, null);
            f = new Frame(f.source(), a, f.line());
        }
        if (a != null && a.ok()) {
            worm.learn(a);
            Anchor after = Anchor.of(a.pathPx(), a, roi, n);
            double prevTimeS = waiting.isEmpty() ? lastLineTimeS : waiting.get(waiting.size() - 1).line().timeS();
            Anchor prev = waiting.isEmpty() ? lastLine : resolve(after);
            if (flipAfterLine && after != null) {
                f = new Frame(f.source(), a, f.line().reversed());
                after = after.reversed();
                flipAfterLine = false;
            }
            lastLine = after;
            lastLineTimeS = f.line().timeS();
            out.accept(prev == null ? f : checkedAgainst(prev, f, after, f.line().timeS() - prevTimeS));
            boolean same = track.observe(after.nodes(), lastWasClean);
            lastWasClean = true;
            before = new Anchor(after.nodes(), after.centroid(), track.predicted(same));
            return;
        }
        lastWasClean = false;
        if (waiting.isEmpty() && !candidate(f)) {
            lastLine = null;
            out.accept(f);
            return;
        }
        waiting.add(f);
        waitingBytes += f.source() != null && f.source().decoded()
                ? (long) f.source().image().width() * f.source().image().height() : 0;
        if (waiting.size() >= settings.maxGapFrames() || waitingBytes > MAX_WAITING_BYTES) {
            resolve(null);
        }
    }

    /** Resolves and passes on the frames still waiting (the clip has ended). */
    void finish() throws IOException {
        resolve(null);
    }

    /**
     * Whether a clean path in the middle of a coil is longer than {@value #LONGEST_OF_BODY} of the
     * worm's length: no worm stretches that far, so the path runs round the coil's loop (a light
     * core or enclosed agar taken for body, filled and thinned to a ring) and the frame is fitted
     * with the coil.
     */
    private boolean runsRound(FrameAnalysis a) {
        return worm.known() && a.pathPx().length() > LONGEST_OF_BODY * worm.body().lengthPx();
    }

    private static boolean candidate(Frame f) {
        FrameAnalysis a = f.analysis();
        return a != null && a.mask() != null && (a.status() == FrameStatus.LOOP || a.status() == FrameStatus.TOO_SHORT);
    }

    /**
     * The clean frame {@code f} (line {@code after}) as it leaves: refitted when an end of its path
     * moved from the line of the frame before ({@code prev}, {@code dtS} earlier) faster than
     * {@code coils.maxEndSpeedLengthsPerS}, the path drawn with the worm's widths leaves more than
     * {@code coils.minPathResidual} of its silhouette unexplained, the pose fitted from that line
     * explains the silhouette better than the path by more than {@code coils.minResidualGain},
     * and the two lie farther apart somewhere than the worm is wide (else they are one line,
     * placed a little differently); else as it came. The refitted line, in the path's end order,
     * is what the next frame is checked against; a coil's fits still start from the clean path.
     */
    private Frame checkedAgainst(Anchor prev, Frame f, Anchor after, double dtS) {
        FrameAnalysis a = f.analysis();
        if (settings.maxEndSpeedLengthsPerS() == 0 || !worm.known() || !(dtS > 0)
                || prev.endJumpPx(after) <= settings.maxEndSpeedLengthsPerS() * dtS * worm.body().lengthPx()) {
            return f;
        }
        PoseFit.Body body = worm.body();
        // a path that explains its silhouette this well has lost no end (and no fit could better it by the gain)
        double pathResidual = fit.residualOf(a.mask(), a.mask(), roi.x() + a.maskBox().x(), roi.y() + a.maskBox().y(),
                after.nodes(), body);
        if (pathResidual <= Math.max(settings.minResidualGain(), settings.minPathResidual())) {
            return f;
        }
        PoseFit.Result r = fitFrom(prev, f, after.centroid(), body, null, false);
        if (!(r.residual() <= settings.maxResidual() && r.residual() < pathResidual - settings.minResidualGain())) {
            return f;
        }
        double[] nodes = Continuity.orderedLike(r.nodesXY(), after.nodes());
        if (Continuity.largestDistance(nodes, after.nodes()) <= 2 * body.largestHalfWidthPx()) {
            return f;
        }
        refitted++;
        lastLine = new Anchor(nodes, after.centroid(), prev.slidePx());
        return new Frame(f.source(), a, f.line().refitted(densified(nodes), r.residual()));
    }

    /**
     * Fits the waiting frames between {@link #before} and {@code after} (either may be null) and
     * passes them on; returns the anchor of the last waiting frame when it was fitted forward and
     * kept, else null.
     */
    private Anchor resolve(Anchor after) throws IOException {
        if (waiting.isEmpty()) {
            return null;
        }
        List<Integer> idx = new ArrayList<>();
        for (int i = 0; i < waiting.size(); i++) {
            if (candidate(waiting.get(i))) {
                idx.add(i);
            }
        }
        PoseFit.Body body = worm.body();
        double[][] centroids = new double[waiting.size()][];
        boolean[] whole = new boolean[waiting.size()];
        // coils.minAreaOfBody: a silhouette holding less of the worm's clean-frame area shows only part of it
        double minArea = body == null ? 0 : settings.minAreaOfBody() * worm.areaPx();
        for (int i : idx) {
            centroids[i] = Anchor.centroid(waiting.get(i).analysis(), roi);
        }
        PoseFit.Result[] fwd = new PoseFit.Result[waiting.size()];
        PoseFit.Result[] bwd = new PoseFit.Result[waiting.size()];
        // clean paths with a thin end alone: no closed coil to slide round, the frame before is a fine start
        boolean onlyThin = before != null && thinFrames.size() == idx.size();
        if (body != null && after != null && !onlyThin) {
            Anchor a = after;
            for (int k = idx.size() - 1; k >= 0; k--) {
                int i = idx.get(k);
                bwd[i] = fitFrom(a, waiting.get(i), centroids[i], body, null, true);
                whole[i] = bwd[i].silhouetteAreaPx() >= minArea;
                a = next(a, whole[i] ? bwd[i] : null, centroids[i]);
            }
        }
        if (body != null && before != null) {
            Anchor a = before;
            for (int i : idx) {
                fwd[i] = fitFrom(a, waiting.get(i), centroids[i], body, bwd[i], true);
                whole[i] = fwd[i].silhouetteAreaPx() >= minArea;
                a = next(a, whole[i] ? fwd[i] : null, centroids[i]);
            }
        }
        boolean[] flipAfter = {false};
        PoseFit.Result[] chosen = Continuity.choose(fwd, bwd, after == null ? null : after.nodes(), flipAfter);
        flipAfterLine = flipAfter[0];
        boolean forward = body != null && before != null;
        Anchor lastFitted = before;
        Anchor lastOfRun = null;
        for (int i = 0; i < waiting.size(); i++) {
            Frame f = waiting.get(i);
            PoseFit.Result r = chosen[i];
            if (r == null) {
                out.accept(f);
                continue;
            }
            boolean keep = r.residual() <= settings.maxResidual() && whole[i];
            boolean thin = thinFrames.contains(f.line().index());
            coilFrames += thin ? 0 : 1;
            Spine path = keep ? densified(r.nodesXY()) : null;
            CentreLineFrame line = thin ? f.line().refitted(path, r.residual()) : f.line().fitted(path, r.residual());
            if (keep) {
                coiled += thin ? 0 : 1;
                refitted += thin ? 1 : 0;
                lastFitted = next(lastFitted, r, centroids[i]);
                lastOfRun = i == waiting.size() - 1 ? lastFitted : null;
            } else {
                unresolved++;
            }
            out.accept(new Frame(f.source(), f.analysis(), line));
        }
        if (after == null) {
            before = lastFitted;
        }
        waiting.clear();
        thinFrames.clear();
        waitingBytes = 0;
        // without a frame before, the fits came backward from after: no check of it against itself
        return forward ? lastOfRun : null;
    }

    /**
     * The fit of {@code f}, whose silhouette's centroid is {@code c}: started from {@code from}
     * moved by the centroids' shift, and from that pose slid a third of a segment either way along
     * itself; when the other direction of time has fitted this frame ({@code other}), from its
     * pose too, in the end order nearer {@code from}'s. {@code waited}: a waiting frame's fit (a
     * coil's, unless the frame is a thin end's), not a clean frame's check.
     */
    private PoseFit.Result fitFrom(Anchor from, Frame f, double[] c, PoseFit.Body body, PoseFit.Result other,
            boolean waited) {
        FrameAnalysis a = f.analysis();
        double[] start = from.nodes().clone();
        for (int i = 0; i < start.length; i += 2) {
            start[i] += c[0] - from.centroid()[0];
            start[i + 1] += c[1] - from.centroid()[1];
        }
        start = TrackSlide.slid(start, from.slidePx());
        double slide = SLIDE_OF_SEGMENT * body.lengthPx() / n;
        List<double[]> others = thinFrames.contains(f.line().index()) ? new ArrayList<>()
                : new ArrayList<>(List.of(TrackSlide.slid(start, -slide), TrackSlide.slid(start, slide)));
        if (other != null) {
            others.add(Continuity.orderedLike(other.nodesXY(), start));
        }
        long t0 = org.wormsim.base.CpuClock.threadNs();
        PoseFit.Result r = fit.apply(a.mask(), a.bodyPixels() == null ? a.mask() : a.bodyPixels(), roi.x() + a.maskBox().x(),
                roi.y() + a.maskBox().y(), start, body, others.toArray(double[][]::new));
        long ns = org.wormsim.base.CpuClock.threadNs() - t0;
        fitCpuNs += ns;
        coilCpuNs += !waited || thinFrames.contains(f.line().index()) ? 0 : ns;
        fits++;
        return r;
    }

    /** The anchor after a fit to a silhouette centred at {@code c}: the fit when it is kept, else {@code from} (the last good pose). */
    private Anchor next(Anchor from, PoseFit.Result r, double[] c) {
        if (r == null || r.residual() > settings.maxResidual()) {
            return from;
        }
        return new Anchor(r.nodesXY(), c, from == null ? 0 : from.slidePx());
    }

    /** The chain through {@code nodes} as a path of points about 1 px apart, like the skeleton path's. */
    static Spine densified(double[] nodes) {
        List<double[]> pts = new ArrayList<>();
        int count = nodes.length / 2;
        for (int k = 0; k < count - 1; k++) {
            double dx = nodes[2 * k + 2] - nodes[2 * k];
            double dy = nodes[2 * k + 3] - nodes[2 * k + 1];
            int steps = Math.max(1, (int) Math.ceil(Math.hypot(dx, dy)));
            for (int s = 0; s < steps; s++) {
                pts.add(new double[] {nodes[2 * k] + dx * s / steps, nodes[2 * k + 1] + dy * s / steps});
            }
        }
        pts.add(new double[] {nodes[nodes.length - 2], nodes[nodes.length - 1]});
        double[] xy = new double[2 * pts.size()];
        for (int i = 0; i < pts.size(); i++) {
            xy[2 * i] = pts.get(i)[0];
            xy[2 * i + 1] = pts.get(i)[1];
        }
        return Spine.of(xy);
    }
}
