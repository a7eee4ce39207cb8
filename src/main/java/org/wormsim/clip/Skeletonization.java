package org.wormsim.clip;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.wormsim.base.InputException;
import org.wormsim.base.Version;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.headtag.RunCheck;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.CentreLineInputs;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;
import org.wormsim.wcon.Wcon;

/**
 * Turns head-tagged centre-line files into skeleton files: each clip is oriented head → tail from
 * its tag ({@link HeadTracker}; runs after long gaps checked by {@link RunCheck}), every path is cut
 * into the pieces of a {@link Segmentation}, and {@code NAME.skeleton.csv} and {@code NAME.wcon}
 * (head "L"; zipped on request) are written with the provenance of both steps. An untagged file is
 * refused with a message saying how to tag it.
 */
public final class Skeletonization {
    private final Segmentation segmentation;
    private final Path outDir;
    private final boolean wconZip;

    /**
     * @param segmentation the pieces every path is cut into
     * @param outDir the output folder
     * @param wconZip whether the WCON output is zipped
     */
    /** Most pieces {@code --uniform} may ask for: a piece of a 1,000 px long worm is then 2 px. */
    public static final int MAX_UNIFORM_PIECES = 500;

    /** {@code --uniform N}: N equal pieces, N in [2, {@value #MAX_UNIFORM_PIECES}]. */
    public static Segmentation uniform(int pieces) {
        if (pieces < 2 || pieces > MAX_UNIFORM_PIECES) {
            throw new InputException("--uniform: must be in [2, " + MAX_UNIFORM_PIECES + "] (a piece of a 1000 px long"
                    + " worm is then 2 px, the finest a tracked centre line resolves), got " + pieces);
        }
        return Segmentation.uniform(pieces);
    }

    public Skeletonization(Segmentation segmentation, Path outDir, boolean wconZip) {
        this.segmentation = segmentation;
        this.outDir = outDir;
        this.wconZip = wconZip;
    }

    /** Skeletonizes one centre-line file; returns its summary line. */
    public String run(Path file) throws IOException {
        CentreLineRecording rec = CentreLineFile.read(file);
        HeadTag tag = rec.headTag();
        if (tag == null) {
            throw new InputException(file + ": no head tag; tag it first: 'wormsim tag " + file
                    + " --head x,y' (pixel position of the head end), 'wormsim tag FOLDER --auto', or the tagging"
                    + " window 'wormsim tag FOLDER'");
        }
        HeadTracker.Result tracked = RunCheck.apply(new HeadTracker().track(rec.frames(), tag), rec.fps());
        SkeletonSeries s = Skeletonizer.of(rec.withFrames(tracked.frames()), segmentation, provenance(file, tag, tracked));
        String name = CentreLineInputs.stem(file);
        Path csv = outDir.resolve(name + SkeletonFile.SUFFIX);
        SkeletonFile.write(csv, s);
        Wcon.write(outDir.resolve(Wcon.fileName(name, wconZip)), s, Wcon.Head.L);
        return String.format(Locale.ROOT, "%s: %d frames, %d skeletons (%s, %s), head unknown in %d -> %s", file,
                s.frames().size(), s.okCount(), segmentation, s.unit().token(),
                tracked.count(HeadTracker.Decision.UNDECIDED), csv);
    }

    private static Map<String, String> provenance(Path file, HeadTag tag, HeadTracker.Result tracked) {
        Map<String, String> prov = new LinkedHashMap<>();
        prov.put("program", "wormsim skeletonize " + Version.get());
        prov.put("centre_line_file", file.toString());
        prov.put("head_tag", String.format(Locale.ROOT, "frame=%d x=%s y=%s source=%s confidence=%s", tag.frame(),
                tag.xPx(), tag.yPx(), tag.source().name().toLowerCase(Locale.ROOT), tag.confidence()));
        prov.put("head_tracking", String.format(Locale.ROOT, "max_jump=%s body lengths, ratio=%s; tracked=%d"
                + " reacquired=%d reoriented=%d undecided=%d no_path=%d; runs=%d", HeadTracker.DEFAULT_MAX_JUMP,
                HeadTracker.DEFAULT_RATIO, tracked.count(HeadTracker.Decision.TRACKED),
                tracked.count(HeadTracker.Decision.REACQUIRED), tracked.count(HeadTracker.Decision.REORIENTED),
                tracked.count(HeadTracker.Decision.UNDECIDED), tracked.count(HeadTracker.Decision.NO_PATH),
                tracked.runs().size()));
        return prov;
    }
}
