package org.wormsim.video;

import java.nio.file.Files;
import java.nio.file.Path;
import org.wormsim.base.Box;
import org.wormsim.base.FrameRange;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;
import org.wormsim.base.Roi;

/**
 * A sequence of gray frames cropped to a region of interest, from a video file or an image folder.
 * Opening validates the input and the ROI and throws {@link InputException} naming the input.
 */
public interface FrameSource extends AutoCloseable {
    /** Full frame width, px (of the first frame for image folders). */
    int width();

    /** Full frame height, px. */
    int height();

    /** The region delivered, in full-frame pixels. */
    Box roi();

    /** Frame rate from the container, or NaN when the input has none (image folders). */
    double nativeFps();

    /** Frames the input claims to hold, or −1 when unknown. */
    int expectedFrames();

    /**
     * The next frame at or after {@code from} and at most {@code to}, or null at the end.
     * Frames that fail to decode come back with an error, not as an exception.
     */
    SourceFrame next();

    @Override
    void close();

    /**
     * Opens a video file or an image folder.
     *
     * @param input file or folder
     * @param roi requested region
     * @param fps frame rate for timestamps, or NaN to use the container's
     * @param frames the frames to deliver
     */
    static FrameSource open(Path input, Roi roi, double fps, FrameRange frames) {
        if (!Files.exists(input)) {
            throw new InputException(input + ": no such file or folder");
        }
        IoProblem.requireFileOrFolder(input);
        if (Files.isDirectory(input)) {
            return new ImageFolderSource(input, roi.box(), fps, frames.from(), frames.to());
        }
        return new VideoFileSource(input, roi.box(), fps, frames.from(), frames.to());
    }

    /** Checks that {@code roi} lies inside a w × h frame; the full frame when null. */
    static Box checkRoi(Path input, Box roi, int w, int h) {
        if (roi == null) {
            return new Box(0, 0, w, h);
        }
        if (roi.x() < 0 || roi.y() < 0 || roi.right() > w || roi.bottom() > h) {
            throw new InputException(input + ": ROI " + roi + " (x,y,w,h) is outside the " + w + "x" + h + " frame");
        }
        return roi;
    }
}
