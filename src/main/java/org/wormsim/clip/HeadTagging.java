package org.wormsim.clip;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.base.InputException;
import org.wormsim.batch.BatchItem;
import org.wormsim.batch.BatchRunner;
import org.wormsim.batch.BatchSummary;
import org.wormsim.headtag.AutoHead;
import org.wormsim.headtag.ManualHead;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.sim.ProgressListener;
import org.wormsim.skeleton.HeadTag;

/**
 * Writes head tags into centre-line files, each rewritten atomically: at the end nearest a point
 * the user gives ({@link ManualHead}), or chosen from the clip's own motion ({@link AutoHead}),
 * recording that the tag is automatic and how confident it is. Automatic tagging keeps the clips a
 * person must check (confidence below {@value AutoHead#PERSON_BELOW}).
 */
public final class HeadTagging {
    private final List<Path> needPerson = new ArrayList<>();

    /**
     * Tags {@code file} at the end of frame {@code frame}'s centre line nearest (x, y), full-frame
     * pixels ({@code frame} null: the first frame with a centre line); returns the summary line.
     */
    public String manual(Path file, double x, double y, Integer frame) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new InputException("--head must be x,y in pixels, got " + x + "," + y);
        }
        CentreLineRecording rec = CentreLineFile.read(file);
        CentreLineFrame f = frame == null ? ManualHead.firstWithPath(rec) : ManualHead.frame(rec, frame);
        if (f == null) {
            throw new InputException(file + ": " + (frame == null ? "no frame has a centre line" : "no frame " + frame));
        }
        HeadTag tag;
        try {
            tag = ManualHead.at(f, x, y);
        } catch (IllegalArgumentException e) {
            throw new InputException(file + ": " + e.getMessage());
        }
        write(file, rec.withHeadTag(tag));
        return describe(file, tag);
    }

    /**
     * Tags {@code file} automatically, unless it holds a manual tag and {@code replaceManual} is
     * false; returns the summary line with the cues.
     */
    public String auto(Path file, boolean replaceManual) {
        CentreLineRecording rec = CentreLineFile.read(file);
        if (rec.headTag() != null && rec.headTag().source() == HeadTag.Source.MANUAL && !replaceManual) {
            return file + ": has a manual tag, kept (--force replaces it)";
        }
        AutoHead.Choice c = AutoHead.choose(rec);
        if (c == null) {
            return file + ": no frame has a centre line, not tagged";
        }
        write(file, rec.withHeadTag(c.tag()));
        if (c.needsPerson()) {
            needPerson.add(file);
        }
        return describe(file, c.tag()) + " (cues for this head: " + c.cues().forChosenHead().describe() + ")";
    }

    /**
     * Tags every file of {@code files} automatically ({@link #auto}), printing a line per file; a
     * file that cannot be read or rewritten fails alone and the others are still tagged. Then prints
     * the clips a person must tag and, when some failed, {@code N of M clips done, K failed:} with a
     * {@code FAILED} line each. One file that fails is a user error (exit 2), as for any one input.
     *
     * @return 0, or {@link BatchSummary#EXIT_PARTIAL} when some files failed
     */
    public int autoAll(List<Path> files, boolean replaceManual, PrintWriter out, PrintWriter err) {
        if (files.size() == 1) {
            out.println(auto(files.get(0), replaceManual));
        }
        List<BatchItem> items = new ArrayList<>();
        for (Path f : files.size() == 1 ? List.<Path>of() : files) {
            items.add(new BatchItem() {
                @Override
                public String id() {
                    return f.toString();
                }

                @Override
                public boolean upToDate() {
                    return false;
                }

                @Override
                public String run() {
                    return auto(f, replaceManual);
                }
            });
        }
        BatchSummary summary = new BatchRunner(out, err, ProgressListener.NONE).run(items, BatchRunner.Mode.FORCE, 1);
        if (needPerson.isEmpty()) {
            out.println(String.format(Locale.ROOT, "every clip tagged with confidence >= %.2f", AutoHead.PERSON_BELOW));
        } else {
            out.println(String.format(Locale.ROOT, "%d of %d clips need a person (confidence < %.2f; 'wormsim tag"
                    + " FOLDER' opens just those):", needPerson.size(), files.size(), AutoHead.PERSON_BELOW));
            for (Path f : needPerson) {
                out.println("  " + f);
            }
        }
        if (!summary.failures().isEmpty()) {
            summary.print(out, "clips");
        }
        out.flush();
        return summary.exitCode();
    }

    /** The clips tagged automatically so far whose confidence is too low to go unchecked. */
    public List<Path> needPerson() {
        return List.copyOf(needPerson);
    }

    /** {@code FILE: head at (x, y) in frame N, auto|manual, confidence C}. */
    private static String describe(Path file, HeadTag t) {
        return String.format(Locale.ROOT, "%s: head at (%.1f, %.1f) in frame %d, %s, confidence %.2f", file, t.xPx(),
                t.yPx(), t.frame(), t.source().name().toLowerCase(Locale.ROOT), t.confidence());
    }

    private static void write(Path file, CentreLineRecording rec) {
        try {
            CentreLineFile.write(file, rec);
        } catch (java.io.IOException e) {
            throw new InputException(file + ": cannot rewrite it with its head tag: " + e.getMessage(), e);
        }
    }
}
