package org.wormsim.video;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Optional;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.wormsim.base.InputException;

/**
 * The frame sizes the analyzer takes (docs/ANALYZER.md): at least {@value #MIN_SIDE} px per side,
 * at most {@value #MAX_SIDE} px per side and {@value #MAX_PIXELS} pixels in all. An image's size is
 * read from its header (PNG, JPEG, TIFF through {@link ImageIO}'s readers, which decode no pixels),
 * so an image that declares a huge size is refused before anything is allocated for it.
 */
final class FrameLimits {
    /**
     * Smallest side, px: the smallest frame {@code render} makes, and the smallest at which every
     * step of the pipeline runs (phase correlation needs a window wider than one pixel).
     */
    static final int MIN_SIDE = 16;
    /** Largest side, px. */
    static final int MAX_SIDE = 16_384;
    /** Most pixels in a frame (2^26, e.g. 8192 × 8192): the local threshold's float working images take about 1 GB. */
    static final int MAX_PIXELS = 1 << 26;

    private FrameLimits() {
    }

    /**
     * Checks a {@code w} × {@code h} frame.
     *
     * @param what names the frame in the message (a file, or a video and a frame index)
     * @throws InputException naming it and its size when it is outside the limits
     */
    static void check(String what, long w, long h) {
        if (w < MIN_SIDE || h < MIN_SIDE) {
            throw new InputException(what + ": " + w + "x" + h + " px is too small to analyze (at least "
                    + MIN_SIDE + "x" + MIN_SIDE + ")");
        }
        if (w > MAX_SIDE || h > MAX_SIDE || w * h > MAX_PIXELS) {
            throw new InputException(what + ": " + w + "x" + h + " px is too large to analyze (at most " + MAX_SIDE
                    + " px per side and " + MAX_PIXELS + " pixels)");
        }
    }

    /** The width and height {@code image}'s header declares, or empty when no reader knows its format. */
    static Optional<int[]> declaredSize(Path image) {
        try (ImageInputStream in = ImageIO.createImageInputStream(image.toFile())) {
            if (in == null) {
                return Optional.empty();
            }
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                return Optional.empty();
            }
            ImageReader r = readers.next();
            try {
                r.setInput(in, true, true);
                return Optional.of(new int[] {r.getWidth(0), r.getHeight(0)});
            } finally {
                r.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
    }

    /** Checks the size {@code image}'s header declares, when it can be read; OpenCV reports the rest. */
    static void checkImage(Path image) {
        declaredSize(image).ifPresent(s -> check(image.toString(), s[0], s[1]));
    }
}
