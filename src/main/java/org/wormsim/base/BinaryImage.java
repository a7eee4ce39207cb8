package org.wormsim.base;

import java.util.Arrays;

/**
 * An immutable binary image on the Java heap, row-major; {@code true} (set) is worm / foreground.
 * A copy of a stage's result (the worm mask, the thinned line) that outlives the frame's native
 * memory, for overlays and tests; the analyzer's stages work on 8-bit OpenCV {@code Mat}s (0 unset,
 * 255 set), which {@code video.MatImages} converts from and to.
 */
public final class BinaryImage {
    private final int width;
    private final int height;
    private final boolean[] set;

    private BinaryImage(int width, int height, boolean[] set) {
        if (width <= 0 || height <= 0 || set.length != width * height) {
            throw new IllegalArgumentException("binary image " + width + "x" + height + " needs "
                    + (long) width * height + " pixels, got " + set.length);
        }
        this.width = width;
        this.height = height;
        this.set = set;
    }

    /** From row-major flags; copied. */
    public static BinaryImage of(int width, int height, boolean[] set) {
        return new BinaryImage(width, height, set.clone());
    }

    /** From row-major flags, not copied: the caller gives up {@code set}. */
    public static BinaryImage wrap(int width, int height, boolean[] set) {
        return new BinaryImage(width, height, set);
    }

    /** From rows where {@code #} (or any char but {@code .} and space) is set; for tests. */
    public static BinaryImage fromAscii(String... rows) {
        int w = rows[0].length();
        boolean[] s = new boolean[w * rows.length];
        for (int y = 0; y < rows.length; y++) {
            if (rows[y].length() != w) {
                throw new IllegalArgumentException("row " + y + " has length " + rows[y].length() + ", expected " + w);
            }
            for (int x = 0; x < w; x++) {
                char c = rows[y].charAt(x);
                s[y * w + x] = c != '.' && c != ' ';
            }
        }
        return new BinaryImage(w, rows.length, s);
    }

    /** Rows of {@code #} and {@code .}, joined by newlines; for tests and messages. */
    public String toAscii() {
        StringBuilder b = new StringBuilder((width + 1) * height);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                b.append(set[y * width + x] ? '#' : '.');
            }
            if (y < height - 1) {
                b.append('\n');
            }
        }
        return b.toString();
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** Whether (x, y) is set; false outside the image. */
    public boolean get(int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height && set[y * width + x];
    }

    /** Number of set pixels. */
    public int count() {
        int n = 0;
        for (boolean b : set) {
            if (b) {
                n++;
            }
        }
        return n;
    }

    /** Bounding box of the set pixels, or null when none is set. */
    public Box bounds() {
        int x0 = width;
        int y0 = height;
        int x1 = -1;
        int y1 = -1;
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                if (set[y * width + x]) {
                    x0 = Math.min(x0, x);
                    x1 = Math.max(x1, x);
                    y0 = Math.min(y0, y);
                    y1 = Math.max(y1, y);
                }
            }
        }
        return x1 < 0 ? null : new Box(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof BinaryImage b && b.width == width && Arrays.equals(b.set, set);
    }

    @Override
    public int hashCode() {
        return 31 * width + Arrays.hashCode(set);
    }

    @Override
    public String toString() {
        return toAscii();
    }
}
