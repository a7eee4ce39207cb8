package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.FramesManifest;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;
import org.wormsim.base.OutputFolder;
import org.wormsim.base.Version;

/**
 * Writes each frame as {@code frame_00000.png}, … (8-bit grey) into a frames folder written as a
 * transaction ({@link OutputFolder}): the frames go into a hidden staging folder, and only
 * {@link #close()} adds the completeness marker ({@link FramesManifest}) and swaps the folder in
 * whole, replacing a frames folder an earlier render left there. {@link #abort()} drops it.
 */
public final class PngFrames implements FrameSink {
    /** The option that names the folder, for messages. */
    public static final String OPTION = "--frames-dir";
    private final OutputFolder folder;
    private final double fps;
    private int written;
    private int width;
    private int height;

    private PngFrames(OutputFolder folder, double fps) {
        this.folder = folder;
        this.fps = fps;
    }

    /**
     * Starts writing the frames folder {@code target}: a new or empty folder, or one an earlier render
     * wrote (it holds {@value FramesManifest#FILE}), which is replaced on {@link #close()}.
     *
     * @throws InputException when {@code target} is a file, a folder of other files, being written by
     *                        another process, or cannot be written
     */
    public static PngFrames begin(Path target, double fps) {
        boolean earlierRender = Files.isDirectory(target) && FramesManifest.in(target).isPresent();
        if (Files.isDirectory(target) && !earlierRender && !isEmpty(target)) {
            throw new InputException(OPTION + " " + target + ": folder is not empty and holds no "
                    + FramesManifest.FILE + " of an earlier render; name a new or empty folder");
        }
        return new PngFrames(OutputFolder.begin(OPTION, target, earlierRender, FramesManifest.FILE), fps);
    }

    private static boolean isEmpty(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            return s.findAny().isEmpty();
        } catch (IOException e) {
            throw new InputException(OPTION + " " + dir + ": cannot list: " + IoProblem.reason(e));
        }
    }

    /** The file of frame {@code index}. */
    public static String name(int index) {
        return String.format(Locale.ROOT, "frame_%05d.png", index);
    }

    @Override
    public void write(int index, GrayImage frame) throws IOException {
        Path file = folder.dir().resolve(name(index));
        AtomicFile.write(file, out -> {
            if (!ImageIO.write(frame.toBufferedImage(), "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
        written++;
        width = frame.width();
        height = frame.height();
    }

    /** Writes the marker and swaps the finished folder in. */
    @Override
    public void close() throws IOException {
        try (folder) {
            new FramesManifest(written, fps, width, height, "wormsim render " + Version.get()).writeInto(folder.dir());
            folder.commit();
        }
    }

    /** Gives up: the staging folder is deleted; the target stays as it was. */
    public void abort() {
        folder.close();
    }
}
