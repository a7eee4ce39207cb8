package org.wormsim.render;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;

/**
 * An 8-bit grey image, rows top to bottom, pixel (x, y) at {@code y * width + x}. Pixel centres are
 * at integer coordinates, x to the right and y down: the pixel frame of the ground-truth files.
 * Immutable once made.
 */
public final class GrayFrame {
    private final int width;
    private final int height;
    private final byte[] pixels;

    /** Takes ownership of {@code pixels} (length width × height). */
    GrayFrame(int width, int height, byte[] pixels) {
        if (width < 1 || height < 1 || pixels.length != width * height) {
            throw new IllegalArgumentException("bad frame " + width + "×" + height + " with " + pixels.length + " px");
        }
        this.width = width;
        this.height = height;
        this.pixels = pixels;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Grey value 0–255 of pixel (x, y). */
    public int get(int x, int y) {
        return pixels[y * width + x] & 0xff;
    }

    /** A copy of the pixels, row-major, top row first. */
    public byte[] toBytes() {
        return pixels.clone();
    }

    /** A {@link BufferedImage#TYPE_BYTE_GRAY} copy, e.g. for PNG via ImageIO. */
    public BufferedImage toImage() {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_BYTE_GRAY);
        byte[] dst = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        System.arraycopy(pixels, 0, dst, 0, pixels.length);
        return img;
    }

    /** Internal access without copying, for the optics and the encoder in this package. */
    byte[] raw() {
        return pixels;
    }
}
