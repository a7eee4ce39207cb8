package org.wormsim.skeleton;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The content of a body file: where the frames came from, how they were analysed, every frame's
 * verdict and path, and the head tag once one is set.
 *
 * @param source path of the analysed video or image folder
 * @param frameWidthPx width of the full frame, px
 * @param frameHeightPx height of the full frame, px
 * @param roi region analysed as x, y, w, h in pixels (the full frame when none was given)
 * @param fps frame rate, frames/s &gt; 0
 * @param umPerPx pixel size, µm/px, or NaN when unknown (coordinates stay in pixels)
 * @param provenance analyzer version and resolved settings, in order
 * @param frames every input frame, in order
 * @param headTag the head tag, or null when untagged
 */
public record BodyRecording(String source, int frameWidthPx, int frameHeightPx, int[] roi, double fps,
        double umPerPx, Map<String, String> provenance, List<BodyFrame> frames, HeadTag headTag) {
    public BodyRecording {
        if (roi == null || roi.length != 4) {
            throw new IllegalArgumentException("roi must be x, y, w, h");
        }
        roi = roi.clone();
        if (!(fps > 0)) {
            throw new IllegalArgumentException("fps must be > 0, got " + fps);
        }
        provenance = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(provenance));
        frames = List.copyOf(frames);
    }

    @Override
    public int[] roi() {
        return roi.clone();
    }

    public boolean hasPixelSize() {
        return Double.isFinite(umPerPx);
    }

    public BodyRecording withHeadTag(HeadTag tag) {
        return new BodyRecording(source, frameWidthPx, frameHeightPx, roi, fps, umPerPx, provenance, frames, tag);
    }
}
