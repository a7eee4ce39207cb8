package org.wormsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.clip.ClipFrames;
import org.wormsim.clip.HeadTagging;
import org.wormsim.headtag.TaggingTool;
import org.wormsim.io.CentreLineInputs;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code wormsim tag}: head tags into centre-line files ({@link HeadTagging}): {@code --head x,y}
 * tags one clip at the end nearest that pixel, {@code --auto} every clip from its own motion and
 * then lists the clips a person must tag; with neither, the tagging window ({@link TaggingTool})
 * opens on those clips.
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

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        List<Path> files = CentreLineInputs.resolve(inputs);
        if (head != null && auto) {
            throw new InputException("choose either --head or --auto");
        }
        HeadTagging tagging = new HeadTagging();
        if (head != null) {
            if (files.size() != 1) {
                throw new InputException("--head tags one clip; " + files.size() + " centre-line files given");
            }
            double[] xy = point(head);
            out.println(tagging.manual(files.get(0), xy[0], xy[1], frame));
            return 0;
        }
        if (!auto) {
            out.println(TaggingTool.showAndWait(files, c -> {
                GrayImage g = c.shown() == null ? null : ClipFrames.frame(c.recording(), c.shown().index());
                return g == null ? null : g.toBufferedImage();
            }));
            return 0;
        }
        return tagging.autoAll(files, force, out, spec.commandLine().getErr());
    }

    private static double[] point(String text) {
        String[] xy = text.split(",");
        try {
            if (xy.length != 2) {
                throw new NumberFormatException();
            }
            return new double[] {Double.parseDouble(xy[0].trim()), Double.parseDouble(xy[1].trim())};
        } catch (NumberFormatException e) {
            throw new InputException("--head must be x,y in pixels, got '" + text + "'");
        }
    }
}
