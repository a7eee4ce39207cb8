package org.wormsim.clip;

import java.nio.file.Files;
import java.nio.file.Path;
import org.wormsim.base.FrameRange;
import org.wormsim.base.GrayImage;
import org.wormsim.base.Roi;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;

/** Single frames of an analysed clip, read again from its source video or image folder. */
public final class ClipFrames {
    private ClipFrames() {
    }

    /** Frame {@code index} of {@code rec}'s source, the whole frame; null when the source is gone or unreadable. */
    public static GrayImage frame(CentreLineRecording rec, int index) {
        Path source = Path.of(rec.source());
        if (!Files.exists(source)) {
            return null;
        }
        try (FrameSource src = FrameSource.open(source, Roi.WHOLE_FRAME, rec.fps(), new FrameRange(index, index))) {
            SourceFrame f = src.next();
            return f == null || !f.decoded() ? null : f.image();
        } catch (RuntimeException e) {
            return null;
        }
    }
}
