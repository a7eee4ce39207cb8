package org.wormsim.headtag;

import java.awt.GraphicsEnvironment;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.function.Function;
import javax.swing.SwingUtilities;
import org.wormsim.base.InputException;

/**
 * The tagging window on the clips of one folder that a person must tag (untagged, or auto-tagged
 * with low confidence; all of them when there are none such), shown until it is closed.
 */
public final class TaggingTool {
    private TaggingTool() {
    }

    /**
     * Opens the window on the folder of {@code files} and waits until it is closed; returns
     * {@code N of M clips tagged}.
     *
     * @param images the frame a clip shows, full-frame pixels (null when it cannot be read)
     */
    public static String showAndWait(List<Path> files, Function<TaggingSession.Clip, BufferedImage> images) {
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
                TaggingWindow w = new TaggingWindow(session, images);
                w.addWindowListener(new WindowAdapter() {
                    @Override
                    public void windowClosed(WindowEvent e) {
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
        return session.taggedCount() + " of " + session.size() + " clips tagged";
    }
}
