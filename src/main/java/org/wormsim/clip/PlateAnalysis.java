package org.wormsim.clip;

import java.io.IOException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Deque;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.TrackTable;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.track.Track;
import org.wormsim.track.TrackEnd;
import org.wormsim.track.TrackStart;
import org.wormsim.track.Tracker;
import org.wormsim.video.FrameSource;
import org.wormsim.video.OverlayWriter;
import org.wormsim.video.SourceFrame;

/**
 * The plate path of {@link ClipAnalysis}: every worm of the clip followed by {@link PlateTracking},
 * then the tracks kept ({@link #kept}). A worm's id is its track's, in the overlay, the files and the WCON alike: each kept track
 * is written as a centre-line file of the whole clip ({@code NAME.body.txt} for the kept track of
 * lowest id, {@code NAME.wormK.body.txt} for the others, K its id), all of them in one WCON with
 * one record per worm, and the track table ({@code NAME.tracks.csv}, every track with its fate) last.
 * The overlay draws each track in its own colour with its id; a frame is drawn once every track
 * placed in it has its verdict.
 */
final class PlateAnalysis {
    private final AnalyzerConfig config;
    private final ClipOutputs out;
    private final ClipProgress progress;

    PlateAnalysis(AnalyzerConfig config, ClipOutputs out, ClipProgress progress) {
        this.config = config;
        this.out = out;
        this.progress = progress;
    }

    /** What the plate path made of a clip: the recordings of the worms kept and the summary's words. */
    record Result(List<CentreLineRecording> worms, String note, Map<FrameStatus, Integer> counts) {
    }

    /**
     * Analyses the clip from {@code src} and writes its outputs; {@code recording} makes a worm's
     * recording from its frames and the provenance to add.
     */
    Result run(FrameSource src, FrameAnalyzer detector, StageTracking stage, double fps, OverlayWriter overlay,
            Recordings recording) throws IOException {
        Frames pending = new Frames(overlay);
        PlateTracking plate = new PlateTracking(config, detector, stage, fps, pending::verdict, pending::placed);
        FramePipeline.drive(src, detector, plate, progress);
        pending.flush(true);
        progress.finish();
        List<Track> all = plate.tracks();
        List<Track> kept = kept(all, fps, plate);
        List<CentreLineRecording> recs = new ArrayList<>();
        List<TrackTable.Row> rows = new ArrayList<>();
        Map<FrameStatus, Integer> counts = new EnumMap<>(FrameStatus.class);
        List<String> ids = new ArrayList<>();
        List<String> files = new ArrayList<>();
        for (Track t : kept) {
            List<CentreLineFrame> frames = plate.framesOf(t.id());
            Map<String, String> prov = new LinkedHashMap<>();
            prov.put("worm", t.id() + " (" + kept.size() + " kept of " + all.size() + " tracks; frames " + t.firstFrame()
                    + " to " + t.lastFrame() + ", started " + token(t.start()) + ", ended " + token(t.end()) + ")");
            recs.add(recording.of(frames, prov));
            ids.add(Integer.toString(t.id()));
            String file = out.wormFile(recs.size() == 1 ? 0 : t.id()).getFileName().toString();
            files.add(file);
            rows.add(row(true, t, frames, file));
            for (CentreLineFrame f : frames) {
                if (kept.size() == 1 || f.index() >= t.firstFrame() && f.index() <= t.lastFrame()) {
                    counts.merge(f.status(), 1, Integer::sum);
                }
            }
        }
        for (Track t : all) {
            if (!kept.contains(t)) {
                rows.add(row(false, t, plate.framesOf(t.id()), "-"));
            }
        }
        rows.sort(Comparator.comparingInt(TrackTable.Row::id));
        if (recs.isEmpty()) {
            List<CentreLineFrame> none = plate.framesOf(-1);
            recs.add(recording.of(none, Map.of("worm", "none found (" + all.size() + " tracks)")));
            none.forEach(f -> counts.merge(f.status(), 1, Integer::sum));
            ids.add("1");
            files.add(out.wormFile(0).getFileName().toString());
        }
        for (int k = 0; k < recs.size(); k++) {
            CentreLineFile.write(out.outDir().resolve(files.get(k)), recs.get(k));
        }
        out.removeWormFilesBut(files);
        out.writePlateWcon(recs, ids);
        if (overlay != null) {
            overlay.commit();
        }
        Map<String, String> header = new LinkedHashMap<>(recs.get(0).provenance());
        header.remove("worm");
        TrackTable.write(out.tracksFile(), header, rows);
        Tracker.Summary s = plate.summary();
        int shortOnes = all.size() - kept.size();
        String note = String.format(Locale.ROOT, "%d %s in %d %s (%d split after touching, %d touching %s%s)",
                kept.size(), kept.size() == 1 ? "worm" : "worms", all.size(), all.size() == 1 ? "track" : "tracks",
                s.splits(), s.touchingEpisodes(), s.touchingEpisodes() == 1 ? "episode" : "episodes",
                shortOnes == 0 ? "" : ", " + shortOnes + " left out" + (config.plate().maxTracks() < all.size()
                        ? " (shorter than " + config.plate().minTrackS() + " s, or beyond the " + config.plate().worms()
                                + " longest)" : " (shorter than " + config.plate().minTrackS() + " s)"));
        note += " (" + out.tracksFile().getFileName() + ")";
        String coils = plate.coilSummary().note();
        return new Result(recs, coils.isEmpty() ? note : note + "; " + coils, counts);
    }

    /** Makes one worm's recording from its frames, with {@code extra} added to the clip's provenance. */
    @FunctionalInterface
    interface Recordings {
        CentreLineRecording of(List<CentreLineFrame> frames, Map<String, String> extra);
    }

    /**
     * The tracks kept, by id: those seen at least {@code plate.minTrackS}, and those a split after
     * touching began or ended whatever their length (a worm's identity given up, not a blip) when
     * they have a centre line in at least one frame (a short piece of a track without one holds
     * nothing to tag or measure); the longest N of them when {@code plate.worms} is N.
     */
    private List<Track> kept(List<Track> all, double fps, PlateTracking plate) {
        List<Track> longEnough = new ArrayList<>();
        for (Track t : all) {
            boolean split = t.start() == TrackStart.SPLIT_AFTER_TOUCH || t.end() == TrackEnd.SPLIT_AFTER_TOUCH;
            boolean seenLong = (t.lastFrame() - t.firstFrame() + 1) / fps >= config.plate().minTrackS();
            if (seenLong || split && plate.framesOf(t.id()).stream().anyMatch(CentreLineFrame::hasLine)) {
                longEnough.add(t);
            }
        }
        int n = config.plate().maxTracks();
        if (longEnough.size() > n) {
            longEnough.sort(Comparator.comparingInt((Track t) -> t.firstFrame() - t.lastFrame()).thenComparingInt(Track::id));
            longEnough = new ArrayList<>(longEnough.subList(0, n));
        }
        longEnough.sort(Comparator.comparingInt(Track::id));
        return longEnough;
    }

    private static TrackTable.Row row(boolean kept, Track t, List<CentreLineFrame> frames, String file) {
        int placed = 0;
        int ok = 0;
        int touching = 0;
        for (CentreLineFrame f : frames) {
            if (f.index() < t.firstFrame() || f.index() > t.lastFrame() || f.status() == FrameStatus.NO_WORM
                    || f.status() == FrameStatus.DECODE_ERROR) {
                continue;
            }
            placed++;
            ok += f.status().hasLine() ? 1 : 0;
            touching += f.status() == FrameStatus.TOUCHING ? 1 : 0;
        }
        return new TrackTable.Row(t.id(), kept, t.firstFrame(), t.lastFrame(), placed, ok, touching, token(t.start()),
                token(t.end()), file);
    }

    private static String token(Enum<?> e) {
        return e.name().toLowerCase(Locale.ROOT);
    }

    /**
     * Frames waiting for the verdicts of the worms placed in them, drawn into the overlay in order
     * once complete; without an overlay they are only counted off.
     */
    private static final class Frames {
        private final OverlayWriter overlay;
        private final Deque<Pending> queue = new ArrayDeque<>();
        private final Map<Integer, Pending> byIndex = new LinkedHashMap<>();

        Frames(OverlayWriter overlay) {
            this.overlay = overlay;
        }

        private static final class Pending {
            final SourceFrame frame;
            final List<Integer> expected;
            final List<OverlayWriter.Worm> worms = new ArrayList<>();

            Pending(SourceFrame frame, List<Integer> expected) {
                this.frame = frame;
                this.expected = expected;
            }
        }

        void placed(SourceFrame f, List<Integer> ids) throws IOException {
            if (overlay == null) {
                return;
            }
            Pending p = new Pending(f, new ArrayList<>(ids));
            queue.add(p);
            byIndex.put(f.index(), p);
            flush(false);
        }

        void verdict(int id, SourceFrame f, FrameAnalysis a, CentreLineFrame line) throws IOException {
            if (overlay == null) {
                return;
            }
            Pending p = byIndex.get(f.index());
            if (p == null) {
                return;
            }
            p.worms.add(new OverlayWriter.Worm(id, a == null ? null : a.mask(), a == null ? null : a.maskBox(),
                    line.hasLine() ? line.pathPx() : null, line.status()));
            p.expected.remove(Integer.valueOf(id));
            flush(false);
        }

        /** Draws the complete frames at the head of the queue; all of them when {@code all}. */
        void flush(boolean all) throws IOException {
            while (overlay != null && !queue.isEmpty() && (all || queue.peek().expected.isEmpty())) {
                Pending p = queue.poll();
                byIndex.remove(p.frame.index());
                p.worms.sort(Comparator.comparingInt(OverlayWriter.Worm::id));
                overlay.writePlate(p.frame.index(), p.frame.decoded() ? p.frame.image() : null, p.worms);
            }
        }
    }
}
