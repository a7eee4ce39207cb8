package org.wormsim.cli;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Roi;
import org.wormsim.headtag.AutoHead;
import org.wormsim.headtag.TaggingSession;
import org.wormsim.headtag.TaggingWindow;
import org.wormsim.base.InputException;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;

/**
 * Opens the tagging window on a folder's centre-line files that a person must tag (untagged, or auto-tagged with
 * low confidence; all of them when there are none such) and waits until it is closed.
 */
final class TagWindowLauncher {
    private TagWindowLauncher() {
    }

    static int open(List<Path> files, PrintWriter out, PrintWriter err) {
        if (GraphicsEnvironment.isHeadless()) {
            throw new InputException("no display for the tagging window; use 'wormsim tag CLIP --head x,y' or"
                    + " 'wormsim tag FOLDER --auto' (or run under a desktop or xvfb-run)");
        }
        Set<Path> folders = new LinkedHashSet<>();
        for (Path f : files) {
            folders.add(f.toAbsolutePath().getParent());
        }
        if (folders.size() != 1) {
            throw new InputException("the tagging window works on one folder at a time, got " + folders);
        }
        TaggingSession session = TaggingSession.open(folders.iterator().next(), AutoHead::needsPerson);
        CountDownLatch closed = new CountDownLatch(1);
        try {
            SwingUtilities.invokeAndWait(() -> {
                TaggingWindow w = new TaggingWindow(session, TagWindowLauncher::firstFrame);
                w.addWindowListener(new java.awt.event.WindowAdapter() {
                    @Override
                    public void windowClosed(java.awt.event.WindowEvent e) {
                        closed.countDown();
                    }
                });
                w.setLocationRelativeTo(null);
                w.setVisible(true);
            });
            closed.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (InvocationTargetException e) {
            throw new IllegalStateException(e.getCause());
        }
        out.println(session.taggedCount() + " of " + session.size() + " clips tagged");
        return 0;
    }

    /** The clip's shown frame from its source video or image folder, full frame; null when unreadable. */
    static BufferedImage firstFrame(TaggingSession.Clip c) {
        if (c.shown() == null || !Files.exists(Path.of(c.recording().source()))) {
            return null;
        }
        int idx = c.shown().index();
        try (FrameSource src = FrameSource.open(Path.of(c.recording().source()), Roi.WHOLE_FRAME, c.recording().fps(), new FrameRange(idx, idx))) {
            SourceFrame f = src.next();
            return f == null || !f.decoded() ? null : f.image().toBufferedImage();
        } catch (RuntimeException e) {
            return null;
        }
    }

}
