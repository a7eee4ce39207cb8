package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.headtag.AutoHead;
import org.wormsim.headtag.ManualHead;
import org.wormsim.io.CentreLineFile;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.HeadTag;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import org.wormsim.io.CentreLineInputs;
/**
 * {@code wormsim tag}: writes head tags into centre-line files (docs/TAGGING.md). {@code --head x,y} tags one
 * clip at the end nearest that pixel; {@code --auto} chooses the head of every clip from motion
 * ({@link AutoHead}), records that the tag is automatic and how confident it is, prints the cues,
 * and ends with the clips a person must tag; with neither, the tagging window opens on the clips
 * that are untagged or auto-tagged with low confidence. Files are rewritten atomically.
 */
@Command(name = "tag", mixinStandardHelpOptions = true,
        description = "Tag the head end of analysed clips (window, --head x,y, or --auto).")
public final class TagCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "CLIP|FOLDER", description = "centre-line files (*.body.txt) or folders of them")
    private List<Path> inputs;

    @Option(names = "--head", paramLabel = "x,y", description = "head position in full-frame pixels (one clip)")
    private String head;

    @Option(names = "--frame", paramLabel = "N", description = "frame the --head position refers to (default: first with a centre line)")
    private Integer frame;

    @Option(names = "--auto", description = "choose the head from the body wave, motion, head swing and taper; lists the clips a person must tag")
    private boolean auto;

    @Option(names = "--force", description = "with --auto: also replace manual tags")
    private boolean force;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    private final List<Path> needPerson = new java.util.ArrayList<>();

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        List<Path> files = CentreLineInputs.resolve(inputs);
        if (head != null && auto) {
            throw new InputException("choose either --head or --auto");
        }
        if (head != null) {
            if (files.size() != 1) {
                throw new InputException("--head tags one clip; " + files.size() + " centre-line files given");
            }
            out.println(manual(files.get(0)));
            return 0;
        }
        if (auto) {
            for (Path f : files) {
                out.println(auto(f));
            }
            if (needPerson.isEmpty()) {
                out.println(String.format(Locale.ROOT, "every clip tagged with confidence >= %.2f", AutoHead.PERSON_BELOW));
            } else {
                out.println(String.format(Locale.ROOT, "%d of %d clips need a person (confidence < %.2f; 'wormsim tag"
                        + " FOLDER' opens just those):", needPerson.size(), files.size(), AutoHead.PERSON_BELOW));
                for (Path f : needPerson) {
                    out.println("  " + f);
                }
            }
            return 0;
        }
        return TagWindowLauncher.open(files, out, spec.commandLine().getErr());
    }

    private String manual(Path file) throws IOException {
        String[] xy = head.split(",");
        double x;
        double y;
        try {
            x = Double.parseDouble(xy[0].trim());
            y = Double.parseDouble(xy[1].trim());
            if (xy.length != 2) {
                throw new NumberFormatException();
            }
        } catch (RuntimeException e) {
            throw new InputException("--head must be x,y in pixels, got '" + head + "'");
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
        CentreLineFile.write(file, rec.withHeadTag(tag));
        return describe(file, tag);
    }

    private String auto(Path file) throws IOException {
        CentreLineRecording rec = CentreLineFile.read(file);
        if (rec.headTag() != null && rec.headTag().source() == HeadTag.Source.MANUAL && !force) {
            return file + ": has a manual tag, kept (--force replaces it)";
        }
        AutoHead.Choice c = AutoHead.choose(rec);
        if (c == null) {
            return file + ": no frame has a centre line, not tagged";
        }
        CentreLineFile.write(file, rec.withHeadTag(c.tag()));
        if (c.needsPerson()) {
            needPerson.add(file);
        }
        return describe(file, c.tag()) + " (cues for this head: " + c.cues().forChosenHead().describe() + ")";
    }

    static String describe(Path file, HeadTag t) {
        return String.format(Locale.ROOT, "%s: head at (%.1f, %.1f) in frame %d, %s, confidence %.2f", file, t.xPx(),
                t.yPx(), t.frame(), t.source().name().toLowerCase(Locale.ROOT), t.confidence());
    }
}
