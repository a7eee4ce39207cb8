package org.wormsim.microscope;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.wormsim.base.GrayImage;

/** Writes each frame as {@code frame_00000.png}, … (8-bit grey) into a folder. */
public final class PngFrames implements FrameSink {
    private final Path dir;

    public PngFrames(Path dir) throws IOException {
        this.dir = Files.createDirectories(dir);
    }

    /** The file of frame {@code index}. */
    public static String name(int index) {
        return String.format(Locale.ROOT, "frame_%05d.png", index);
    }

    @Override
    public void write(int index, GrayImage frame) throws IOException {
        Path tmp = dir.resolve("." + name(index) + ".part");
        if (!ImageIO.write(frame.toBufferedImage(), "png", tmp.toFile())) {
            throw new IOException("no PNG writer available");
        }
        Files.move(tmp, dir.resolve(name(index)), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
    }

    @Override
    public void close() {
    }
}
