package org.wormsim.video;

import org.wormsim.base.GrayImage;

/**
 * One decoded input frame: the region of interest as a gray image, or why it could not be decoded.
 *
 * @param index frame index in the source, ≥ 0
 * @param timeS timestamp, s (index / fps)
 * @param image the ROI pixels, or null when decoding failed
 * @param frameWidth full frame width, px (0 when unknown)
 * @param frameHeight full frame height, px (0 when unknown)
 * @param error why decoding failed, or null
 */
public record SourceFrame(int index, double timeS, GrayImage image, int frameWidth, int frameHeight, String error) {
    public SourceFrame {
        if ((image == null) == (error == null)) {
            throw new IllegalArgumentException("frame " + index + ": exactly one of image and error");
        }
    }

    public boolean decoded() {
        return image != null;
    }
}
