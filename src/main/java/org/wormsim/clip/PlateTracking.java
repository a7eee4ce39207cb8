package org.wormsim.clip;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.analyzer.PlateFrame;
import org.wormsim.analyzer.WormRegions;
import org.wormsim.base.Box;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.track.Detection;
import org.wormsim.track.Placement;
import org.wormsim.track.Role;
import org.wormsim.track.Tracker;
import org.wormsim.video.SourceFrame;

/**
 * Every worm of a plate, frame by frame ({@code plate.worms} other than 1): the worm-like regions
 * of the whole ROI ({@link FrameAnalyzer#regions}) are linked into tracks by a {@link Tracker};
 * each worm alone in its region goes through the rest of the single-worm pipeline with its own
 * {@link FrameAnalyzer} and its own {@link CoilResolution} (so its recent lengths, learned body
 * and coils are its own), worms in a merged region are {@code touching} for that frame, and the
 * frames of each track leave in order with their track's id. The plate position of each frame is
 * measured as for one worm, with every worm's box (as its analysis found it) left out.
 */
final class PlateTracking implements FramePipeline.Consumer {
    /** A region of at least this many times a worm's typical area may hold two touching worms. */
    static final double MERGE_AREA_RATIO = 1.5;
    /** A region below this fraction of a nearby worm's typical area, next to it, is a piece of that worm. */
    static final double PART_AREA_FRACTION = 0.5;
    /** After worms part, the best re-link must cost this much less than the next best, else identities are split. */
    static final double AMBIGUITY_MARGIN = 0.5;
    /** A track unseen for longer than this ends, s. */
    static final double MAX_MISSING_S = 0.5;

    /** Receives each track's frames in order, as they become final (frames of a coil once it is resolved). */
    @FunctionalInterface
    interface Sink {
        void accept(int trackId, SourceFrame frame, FrameAnalysis analysis, CentreLineFrame line) throws IOException;
    }

    /** One worm being followed: its pipeline state and its frames so far. */
    private final class Worm {
        final FrameAnalyzer analyzer;
        final CoilResolution coils;
        final List<CentreLineFrame> frames = new ArrayList<>();

        Worm(int id) {
            analyzer = new FrameAnalyzer(config, roi);
            coils = new CoilResolution(config.coils(), roi, r -> {
                frames.add(r.line());
                sink.accept(id, r.source(), r.analysis(), r.line());
            });
        }
    }

    private final AnalyzerConfig config;
    private final Box roi;
    private final FrameAnalyzer detector;
    private final StageTracking stage;
    private final Tracker tracker;
    private final Sink sink;
    private final Map<Integer, Worm> worms = new LinkedHashMap<>();
    private final List<Integer> indices = new ArrayList<>();
    private final List<Double> times = new ArrayList<>();
    private final Set<Integer> undecoded = new HashSet<>();
    private final FramePlacements placed;
    /** The median area of the worms seen alone in the last frame that had any, px; NaN before. */
    private double wormAreaPx = Double.NaN;

    /**
     * @param detector finds the regions (and decides the clip's polarity in its prepare step)
     * @param stage measures the plate position, or null
     * @param fps the clip's frame rate, for {@link #MAX_MISSING_S}
     * @param placed told of the tracks placed in each frame, before their frames leave
     */
    PlateTracking(AnalyzerConfig config, FrameAnalyzer detector, StageTracking stage, double fps, Sink sink,
            FramePlacements placed) {
        this.config = config;
        this.roi = detector.roi();
        this.detector = detector;
        this.stage = stage;
        this.sink = sink;
        this.placed = placed;
        this.tracker = new Tracker(new Tracker.Settings(config.tracking().searchMarginPx(),
                Math.max(2, (int) Math.round(MAX_MISSING_S * fps)), MERGE_AREA_RATIO, PART_AREA_FRACTION,
                AMBIGUITY_MARGIN));
    }

    /** Told which tracks a frame holds when it is read, so that per-frame outputs can wait for all of them. */
    @FunctionalInterface
    interface FramePlacements {
        void placed(SourceFrame frame, List<Integer> trackIds) throws IOException;
    }

    @Override
    public void accept(SourceFrame f, FrameAnalyzer.Prepared prepared) throws IOException {
        indices.add(f.index());
        times.add(f.timeS());
        if (prepared == null) {
            undecoded.add(f.index());
            tracker.next(f.index(), List.of());
            placed.placed(f, List.of());
            return;
        }
        try (PlateFrame frame = detector.plate(prepared, wormAreaPx)) {
            List<WormRegions.Region> regions = frame.regions();
            Box field = new Box(0, 0, roi.w(), roi.h());
            List<Detection> dets = new ArrayList<>(regions.size());
            for (WormRegions.Region r : regions) {
                Box b = r.box();
                boolean edge = b.x() == 0 || b.y() == 0 || b.right() == field.w() || b.bottom() == field.h();
                dets.add(new Detection(b, r.xPx(), r.yPx(), r.areaPx(), edge, r.wormShaped()));
            }
            List<Placement> ps = tracker.next(f.index(), dets);
            List<Integer> ids = new ArrayList<>();
            for (Placement p : ps) {
                if (p.role() != Role.PART && !ids.contains(p.trackId())) {
                    ids.add(p.trackId());
                }
            }
            placed.placed(f, ids);
            learnWormArea(ps, dets);
            List<Worm> ws = new ArrayList<>();
            List<FrameAnalysis> as = new ArrayList<>();
            List<CentreLineFrame> lines = new ArrayList<>();
            List<Box> wormBoxes = new ArrayList<>();
            for (Placement p : ps) {
                if (p.role() == Role.PART) {
                    wormBoxes.add(regions.get(p.detection()).box());
                    continue;
                }
                Worm w = worms.computeIfAbsent(p.trackId(), Worm::new);
                FrameAnalysis a;
                CentreLineFrame line;
                if (p.role() == Role.TOUCHING) {
                    a = frame.touching(p.detection());
                    line = CentreLineFrame.without(f.index(), f.timeS(), FrameStatus.TOUCHING);
                } else {
                    List<Integer> parts = new ArrayList<>();
                    for (Placement q : ps) {
                        if (q.role() == Role.PART && q.trackId() == p.trackId()) {
                            parts.add(q.detection());
                        }
                    }
                    a = w.analyzer.analyzeRegion(frame, p.detection(), parts);
                    double[] wd = a.ok() ? a.endWidthsPx() : new double[] {Double.NaN, Double.NaN};
                    line = new CentreLineFrame(f.index(), f.timeS(), a.status(), a.pathPx()).withEndWidths(wd[0], wd[1]);
                }
                wormBoxes.add(a.maskBox() != null ? a.maskBox() : regions.get(p.detection()).box());
                ws.add(w);
                as.add(a);
                lines.add(line);
            }
            double[] at = stage == null ? null : stage.next(f.index(), f.timeS(), f.image(),
                    wormBoxes.toArray(new Box[0]));
            double sx = at == null ? Double.NaN : at[0];
            double sy = at == null ? Double.NaN : at[1];
            for (int k = 0; k < ws.size(); k++) {
                ws.get(k).coils.accept(new CoilResolution.Frame(f, as.get(k), lines.get(k).withStage(sx, sy)));
            }
        }
    }

    /** The median area of the worms placed alone in this frame becomes the worms' typical area. */
    private void learnWormArea(List<Placement> ps, List<Detection> dets) {
        double[] a = ps.stream().filter(p -> p.role() == Role.ALONE).mapToDouble(p -> dets.get(p.detection()).areaPx())
                .sorted().toArray();
        if (a.length > 0) {
            wormAreaPx = a[a.length / 2];
        }
    }

    @Override
    public void finish() throws IOException {
        for (Worm w : worms.values()) {
            w.coils.finish();
        }
    }

    /** The tracks as they ended; call after {@link #finish}. */
    List<org.wormsim.track.Track> tracks() {
        return tracker.finish();
    }

    Tracker.Summary summary() {
        return tracker.summary();
    }

    /**
     * Track {@code id}'s frames over the whole clip, in order: its own where it was placed, else
     * {@code decode_error} for frames that failed to decode and {@code no_worm} for the rest.
     */
    List<CentreLineFrame> framesOf(int id) {
        Map<Integer, CentreLineFrame> own = new LinkedHashMap<>();
        Worm w = worms.get(id);
        if (w != null) {
            for (CentreLineFrame c : w.frames) {
                own.put(c.index(), c);
            }
        }
        List<CentreLineFrame> out = new ArrayList<>(indices.size());
        for (int i = 0; i < indices.size(); i++) {
            int k = indices.get(i);
            CentreLineFrame c = own.get(k);
            out.add(c != null ? c : CentreLineFrame.without(k, times.get(i),
                    undecoded.contains(k) ? FrameStatus.DECODE_ERROR : FrameStatus.NO_WORM));
        }
        return out;
    }

    /** What the pose fits of all worms did, summed. */
    CoilResolution.Summary coilSummary() {
        CoilResolution.Summary sum = new CoilResolution.Summary(0, 0, 0, 0, 0, 0, 0);
        for (Worm w : worms.values()) {
            sum = sum.plus(w.coils.summary());
        }
        return sum;
    }
}
