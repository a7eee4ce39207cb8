package org.wormsim.base;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.util.Arrays;

/**
 * An immutable 8-bit grey image on the Java heap, row-major, values 0 (black) … 255 (white), pixel
 * (x, y) at {@code y * width + x} with x to the right and y down: a decoded video frame on its way
 * to the analysis, a rendered microscope frame on its way to the encoder, what overlays and the
 * tagging window show. The analyzer's stages work on OpenCV {@code Mat}s made from it by
 * {@code video.MatImages}.
 */
public final class GrayImage {
    private final int width;
    private final int height;
    private final byte[] pixels;

    private GrayImage(int width, int height, byte[] pixels) {
        if (width <= 0 || height <= 0 || pixels.length != width * height) {
            throw new IllegalArgumentException("gray image " + width + "x" + height + " needs " + (long) width * height
                    + " pixels, got " + pixels.length);
        }
        this.width = width;
        this.height = height;
        this.pixels = pixels;
    }

    /** From row-major pixels; copied. */
    public static GrayImage of(int width, int height, byte[] pixels) {
        return new GrayImage(width, height, pixels.clone());
    }

    /** Takes ownership of {@code pixels}: the caller must not touch the array afterwards. */
    public static GrayImage wrap(int width, int height, byte[] pixels) {
        return new GrayImage(width, height, pixels);
    }

    /**
     * From rows of digits 0–9 (0 black … 9 white, scaled to 0 … 255); for tests.
     */
    public static GrayImage fromAscii(String... rows) {
        int w = rows[0].length();
        byte[] p = new byte[w * rows.length];
        for (int y = 0; y < rows.length; y++) {
            if (rows[y].length() != w) {
                throw new IllegalArgumentException("row " + y + " has length " + rows[y].length() + ", expected " + w);
            }
            for (int x = 0; x < w; x++) {
                p[y * w + x] = (byte) Math.round((rows[y].charAt(x) - '0') * 255 / 9.0);
            }
        }
        return new GrayImage(w, rows.length, p);
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Value at (x, y), 0 … 255. */
    public int get(int x, int y) {
        return pixels[y * width + x] & 0xFF;
    }

    /** A copy of the pixels. */
    public byte[] toArray() {
        return pixels.clone();
    }

    /** The pixels of {@code box} (which must lie inside the image) as a new image. */
    public GrayImage crop(Box box) {
        if (box.x() < 0 || box.y() < 0 || box.right() > width || box.bottom() > height) {
            throw new IllegalArgumentException("crop " + box + " is outside the " + width + "x" + height + " image");
        }
        byte[] p = new byte[box.w() * box.h()];
        for (int y = 0; y < box.h(); y++) {
            System.arraycopy(pixels, (box.y() + y) * width + box.x(), p, y * box.w(), box.w());
        }
        return new GrayImage(box.w(), box.h(), p);
    }

    /** A {@link BufferedImage#TYPE_BYTE_GRAY} copy, e.g. for PNG through ImageIO or a Swing view. */
    public BufferedImage toBufferedImage() {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_BYTE_GRAY);
        byte[] dst = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        System.arraycopy(pixels, 0, dst, 0, pixels.length);
        return img;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof GrayImage g && g.width == width && Arrays.equals(g.pixels, pixels);
    }

    @Override
    public int hashCode() {
        return 31 * width + Arrays.hashCode(pixels);
    }
}
