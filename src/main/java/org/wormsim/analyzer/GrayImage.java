package org.wormsim.analyzer;

import java.util.Arrays;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;

/**
 * An immutable 8-bit gray image on the Java heap, row-major, values 0 (black) … 255 (white): how a
 * decoded frame travels from the decoder thread to the pipeline, and what overlays and stage-motion
 * measurement read. The pipeline's stages work on OpenCV {@link Mat}s made by {@link #toMat()}.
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

    /** A copy of an 8-bit single-channel Mat (which may be a view into a larger one). */
    public static GrayImage of(Mat m) {
        if (m.type() != opencv_core.CV_8UC1) {
            throw new IllegalArgumentException("expected an 8-bit gray Mat, got type " + m.type());
        }
        return new GrayImage(m.cols(), m.rows(), bytes(m));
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

    /** A new 8-bit single-channel Mat holding these pixels; the caller closes it. */
    public Mat toMat() {
        Mat m = new Mat(height, width, opencv_core.CV_8UC1);
        m.data().put(pixels);
        return m;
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

    /** The bytes of an 8-bit single-channel Mat, row by row (copied; the Mat may be a view). */
    static byte[] bytes(Mat m) {
        int w = m.cols();
        int h = m.rows();
        byte[] p = new byte[w * h];
        if (m.isContinuous()) {
            m.data().get(p);
            return p;
        }
        try (Mat c = m.clone()) {
            c.data().get(p);
        }
        return p;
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
