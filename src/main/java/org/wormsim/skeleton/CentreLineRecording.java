package org.wormsim.skeleton;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.base.Box;

/**
 * A clip's centre lines, the content of a centre-line file: where the frames came from, how they
 * were analysed, every frame's verdict and path, and the head tag once one is set.
 *
 * @param source path of the analysed video or image folder
 * @param frameWidthPx width of the full frame, px
 * @param frameHeightPx height of the full frame, px
 * @param roi region analysed, full-frame pixels (the full frame when none was given)
 * @param fps frame rate, frames/s &gt; 0
 * @param umPerPx pixel size, µm/px, or NaN when unknown (coordinates stay in pixels)
 * @param provenance analyzer version and resolved settings, in order
 * @param frames every input frame, in order
 * @param headTag the head tag, or null when untagged
 */
public record CentreLineRecording(String source, int frameWidthPx, int frameHeightPx, Box roi, double fps,
        double umPerPx, Map<String, String> provenance, List<CentreLineFrame> frames, HeadTag headTag) {
    public CentreLineRecording {
        if (roi == null) {
            throw new IllegalArgumentException("roi is missing");
        }
        if (!(fps > 0)) {
            throw new IllegalArgumentException("fps must be > 0, got " + fps);
        }
        provenance = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(provenance));
        frames = List.copyOf(frames);
    }

    public boolean hasPixelSize() {
        return Double.isFinite(umPerPx);
    }

    public CentreLineRecording withHeadTag(HeadTag tag) {
        return new CentreLineRecording(source, frameWidthPx, frameHeightPx, roi, fps, umPerPx, provenance, frames, tag);
    }

    /** The same clip with other frames (e.g. oriented head first), its head tag kept. */
    public CentreLineRecording withFrames(List<CentreLineFrame> f) {
        return new CentreLineRecording(source, frameWidthPx, frameHeightPx, roi, fps, umPerPx, provenance, f, headTag);
    }
}
