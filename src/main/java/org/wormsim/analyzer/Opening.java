package org.wormsim.analyzer;

/**
 * Morphological opening (erosion then dilation, Serra 1982) with a (2r+1) × (2r+1) square: removes
 * set structures narrower than 2r+1 pixels, such as the faint track an agar groove leaves behind
 * the tail or speckle touching the worm, while bodies wider than that keep their shape (corners
 * and a tapering tail tip lose up to r pixels). Radius 0 returns the image unchanged. Both steps
 * are separable: a row pass and a column pass each.
 */
public final class Opening {
    private final int r;

    /** @param radiusPx r, ≥ 0 */
    public Opening(int radiusPx) {
        if (radiusPx < 0) {
            throw new org.wormsim.model.ConfigException("openingRadiusPx", "must be >= 0, got " + radiusPx);
        }
        this.r = radiusPx;
    }

    public BinaryImage apply(BinaryImage in) {
        if (r == 0) {
            return in;
        }
        int w = in.width();
        int h = in.height();
        boolean[] eroded = pass(pass(in.raw(), w, h, true, true), w, h, false, true);
        boolean[] opened = pass(pass(eroded, w, h, true, false), w, h, false, false);
        return BinaryImage.wrap(w, h, opened);
    }

    /** One 1-D pass of width 2r+1 along rows (or columns): all set (erode) or any set (dilate). */
    private boolean[] pass(boolean[] src, int w, int h, boolean rows, boolean erode) {
        return rows ? rowPass(src, w, h, erode) : columnPass(src, w, h, erode);
    }

    private boolean[] rowPass(boolean[] src, int w, int h, boolean erode) {
        boolean[] out = new boolean[src.length];
        int full = 2 * r + 1;
        for (int y = 0; y < h; y++) {
            int base = y * w;
            // running count of set pixels in [x-r, x+r]; outside the image counts as unset
            int count = 0;
            for (int i = 0; i < Math.min(r, w); i++) {
                count += src[base + i] ? 1 : 0;
            }
            for (int x = 0; x < w; x++) {
                if (x + r < w && src[base + x + r]) {
                    count++;
                }
                if (x - r - 1 >= 0 && src[base + x - r - 1]) {
                    count--;
                }
                out[base + x] = erode ? count == full : count > 0;
            }
        }
        return out;
    }

    /** The column pass, in row-major order with one running count per column (cache friendly). */
    private boolean[] columnPass(boolean[] src, int w, int h, boolean erode) {
        boolean[] out = new boolean[src.length];
        int full = 2 * r + 1;
        int[] count = new int[w];
        for (int y = 0; y < Math.min(r, h); y++) {
            for (int x = 0; x < w; x++) {
                count[x] += src[y * w + x] ? 1 : 0;
            }
        }
        for (int y = 0; y < h; y++) {
            int add = (y + r) * w;
            int drop = (y - r - 1) * w;
            boolean hasAdd = y + r < h;
            boolean hasDrop = y - r - 1 >= 0;
            for (int x = 0; x < w; x++) {
                if (hasAdd && src[add + x]) {
                    count[x]++;
                }
                if (hasDrop && src[drop + x]) {
                    count[x]--;
                }
                out[y * w + x] = erode ? count[x] == full : count[x] > 0;
            }
        }
        return out;
    }
}
