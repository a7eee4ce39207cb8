package org.wormsim.microscope;

/**
 * An orthographic camera looking straight down on the agar, as a microscope does: image centre at
 * world (centreXUm, centreYUm), square pixels of {@code umPerPx}. World +x is image right, world +y
 * is image up, so pixel y (down) is mirrored.
 *
 * @param width image width, px ≥ 1
 * @param height image height, px ≥ 1
 * @param umPerPx pixel size, µm &gt; 0
 * @param centreXUm world x at the image centre, µm
 * @param centreYUm world y at the image centre, µm
 */
public record TopDownView(int width, int height, double umPerPx, double centreXUm, double centreYUm) {
    public TopDownView {
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("image size must be positive, got " + width + "×" + height);
        }
        if (!(umPerPx > 0) || !Double.isFinite(umPerPx)) {
            throw new IllegalArgumentException("pixel size must be > 0 µm, got " + umPerPx);
        }
    }

    /** Image x (pixel centres at integers) of world x. */
    public double pixelX(double xUm) {
        return (xUm - centreXUm) / umPerPx + (width - 1) / 2.0;
    }

    /** Image y (down, pixel centres at integers) of world y. */
    public double pixelY(double yUm) {
        return (height - 1) / 2.0 - (yUm - centreYUm) / umPerPx;
    }

    /** The same view moved to a new centre. */
    public TopDownView centredAt(double xUm, double yUm) {
        return new TopDownView(width, height, umPerPx, xUm, yUm);
    }
}
