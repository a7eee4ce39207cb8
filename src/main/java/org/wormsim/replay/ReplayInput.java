package org.wormsim.replay;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.Bounds;
import org.wormsim.base.InputException;
import org.wormsim.features.Posture;
import org.wormsim.io.Kymogram;
import org.wormsim.io.SkeletonInputs;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;
import org.wormsim.wcon.WconReader;

/**
 * What a replay plays: per frame, the turning angles of the measured worm cut into equal segments,
 * head first, and, where the file has positions, the worm's centroid and the first frame's head
 * and direction, all in body lengths (the file's units over its median centre-line length).
 *
 * <p>A kymogram CSV ({@link Kymogram}) gives its angles as they are and no positions. A skeleton
 * file or a WCON ({@link SkeletonInputs#load}) gives centre lines; each is cut at equal arc
 * lengths into {@link #SEGMENTS} segments ({@link Segmentation#uniform}), whose turning angles and
 * centroid are {@link Posture}'s. Frames before the first centre line and after the last are left out; frames between
 * without one are filled by linear interpolation of the angles and the centroid on both sides and
 * counted in {@link #interpolated()}.
 *
 * @param file where it was read from
 * @param fps frames per second
 * @param firstFrame the file's frame number (skeleton files: position) of row 0
 * @param angles per frame, the turning angles, rad
 * @param centroids per frame, (x, y) of the centroid in body lengths; empty without positions
 * @param head (x, y) of frame 0's head tip in body lengths, or null without positions
 * @param firstSegmentRad direction of frame 0's first segment, head → tail, rad (NaN without positions)
 * @param interpolated frames filled by interpolation
 */
public record ReplayInput(Path file, double fps, int firstFrame, List<double[]> angles, List<double[]> centroids,
        double[] head, double firstSegmentRad, int interpolated) {
    /** Most frames a replay may have. */
    public static final int MAX_FRAMES = 1_000_000;
    /**
     * Equal segments a centre line is cut into: 25, as the default body and ElegansBot's kymograms
     * ({@link org.wormsim.control.BendTrack} resamples them onto any body).
     */
    public static final int SEGMENTS = 25;

    /** Whether the file gave positions (a real path to compare with). */
    public boolean hasPath() {
        return !centroids.isEmpty();
    }

    /** Time of the last frame, s. */
    public double durationS() {
        return (angles.size() - 1) / fps;
    }

    /**
     * Reads {@code file}: a kymogram CSV by its header, else a skeleton file or WCON by its name.
     *
     * @param fps frames per second, or NaN to take the file's (a kymogram has none)
     * @throws InputException naming the file, frame or option when it cannot be replayed
     */
    public static ReplayInput read(Path file, double fps) {
        return read(file, fps, null);
    }

    /**
     * As {@link #read(Path, double)}; {@code wormId} picks the worm of a WCON that holds several
     * (null: the file's only worm).
     */
    public static ReplayInput read(Path file, double fps, String wormId) {
        if (!Double.isNaN(fps) && !(fps > 0 && fps <= 1e6)) {
            throw new InputException("--replay-fps: must be > 0 and <= 1e6 frames/s, got " + Bounds.show(fps));
        }
        if (isKymogram(file)) {
            if (Double.isNaN(fps)) {
                throw new InputException(file + ": a kymogram has no frame rate; give it with --replay-fps F");
            }
            Kymogram k = Kymogram.read(file, MAX_FRAMES);
            List<double[]> a = new ArrayList<>(k.frameCount());
            for (int i = 0; i < k.frameCount(); i++) {
                a.add(k.angles(i));
            }
            return checked(new ReplayInput(file, fps, k.firstFrame(), a, List.of(), null, Double.NaN, 0));
        }
        if (wormId != null && !SkeletonInputs.isWcon(file)) {
            throw new InputException("--replay-id " + wormId + ": " + file + " is no WCON; only a WCON holds several worms");
        }
        SkeletonSeries s = SkeletonInputs.isWcon(file) ? worm(file, wormId) : SkeletonInputs.load(file);
        if (s.centroidOnly()) {
            throw new InputException(file + ": holds centroids only; a replay needs centre lines");
        }
        return of(file, s, Double.isNaN(fps) ? s.fps() : fps);
    }

    /**
     * The replay of the centre lines of {@code s}, read from {@code file}, at {@code fps}.
     *
     * @throws InputException naming the file or frame when it cannot be replayed
     */
    public static ReplayInput of(Path file, SkeletonSeries s, double fps) {
        return checked(fromLines(file, s, fps, SEGMENTS));
    }

    /** The worm {@code id} of a WCON, or its only worm when {@code id} is null. */
    private static SkeletonSeries worm(Path file, String id) {
        WconReader.Contents c = WconReader.readAll(file);
        if (id == null) {
            if (c.worms().size() != 1) {
                throw new InputException(file + ": holds " + c.worms().size() + " worms (ids " + c.ids()
                        + "); pick one with --replay-id");
            }
            return c.worms().get(0).series();
        }
        return c.worms().stream().filter(w -> w.id().equals(id)).map(WconReader.Worm::series).findFirst()
                .orElseThrow(() -> new InputException("--replay-id " + id + ": " + file + " holds no worm of that id (ids "
                        + c.ids() + ")"));
    }

    private static ReplayInput checked(ReplayInput in) {
        if (in.angles().size() < 2) {
            throw new InputException(in.file() + ": a replay needs at least 2 frames, the file has " + in.angles().size());
        }
        return in;
    }

    private static boolean isKymogram(Path file) {
        String n = file.getFileName().toString();
        if (!n.endsWith(".csv") || SkeletonInputs.isWcon(file)) {
            return false;
        }
        try (var t = org.wormsim.base.TextLines.open(file)) {
            String first = t.next();
            return first != null && first.startsWith("frame,joint");
        } catch (java.io.IOException e) {
            throw new InputException(file + ": cannot read: " + e.getMessage());
        }
    }

    private static ReplayInput fromLines(Path file, SkeletonSeries s, double fps, int segments) {
        List<SkeletonFrame> frames = s.frames();
        int first = -1;
        int last = -1;
        List<Double> lengths = new ArrayList<>();
        for (int i = 0; i < frames.size(); i++) {
            if (frames.get(i).hasLine()) {
                double len = frames.get(i).spine().length();
                if (!(len > 0) || !Double.isFinite(len)) {
                    throw new InputException(file + ": frame " + frames.get(i).index() + ": its centre line has length "
                            + len + "; a replay needs a line of positive length");
                }
                lengths.add(len);
                last = i;
                first = first < 0 ? i : first;
            }
        }
        if (first < 0 || last == first) {
            throw new InputException(file + ": a replay needs centre lines on at least 2 frames, the file has "
                    + (first < 0 ? 0 : 1));
        }
        double body = lengths.stream().mapToDouble(Double::doubleValue).sorted().toArray()[lengths.size() / 2];
        Segmentation cut = Segmentation.uniform(segments);
        List<double[]> angles = new ArrayList<>();
        List<double[]> centroids = new ArrayList<>();
        double[] head = null;
        double phi0 = Double.NaN;
        int gaps = 0;
        for (int i = first; i <= last; i++) {
            SkeletonFrame f = frames.get(i);
            if (!f.hasLine()) {
                angles.add(null);
                centroids.add(null);
                gaps++;
                continue;
            }
            Spine p = cut.cut(f.spine());
            Posture pose = Posture.of(p);
            double[] a = pose.bendRad();
            for (double v : a) {
                if (!Double.isFinite(v)) {
                    throw new InputException(file + ": frame " + f.index() + ": its centre line folds back on itself"
                            + " (two points coincide); its bends are undefined");
                }
            }
            angles.add(a);
            centroids.add(new double[] {pose.cx() / body, pose.cy() / body});
            if (head == null) {
                head = new double[] {p.x(0) / body, p.y(0) / body};
                phi0 = Math.atan2(p.y(1) - p.y(0), p.x(1) - p.x(0));
            }
        }
        fill(angles);
        fill(centroids);
        return new ReplayInput(file, fps, first, angles, centroids, head, phi0, gaps);
    }

    /** Fills null runs by linear interpolation between the arrays on both sides (both exist: the ends are lines). */
    private static void fill(List<double[]> rows) {
        for (int i = 0; i < rows.size(); i++) {
            if (rows.get(i) != null) {
                continue;
            }
            int j = i;
            while (rows.get(j) == null) {
                j++;
            }
            double[] a = rows.get(i - 1);
            double[] b = rows.get(j);
            for (int k = i; k < j; k++) {
                double w = (k - i + 1) / (double) (j - i + 1);
                double[] v = new double[a.length];
                for (int c = 0; c < a.length; c++) {
                    v[c] = a[c] + w * (b[c] - a[c]);
                }
                rows.set(k, v);
            }
            i = j;
        }
    }
}
