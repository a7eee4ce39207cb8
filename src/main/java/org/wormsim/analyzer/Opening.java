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
        boolean[] out = new boolean[src.length];
        int len = rows ? w : h;
        int lines = rows ? h : w;
        int stride = rows ? 1 : w;
        for (int line = 0; line < lines; line++) {
            int base = rows ? line * w : line;
            // running count of set pixels in the window [i-r, i+r] (outside the image counts as unset)
            int count = 0;
            for (int i = 0; i < Math.min(r, len); i++) {
                count += src[base + i * stride] ? 1 : 0;
            }
            for (int i = 0; i < len; i++) {
                int add = i + r;
                if (add < len && src[base + add * stride]) {
                    count++;
                }
                int drop = i - r - 1;
                if (drop >= 0 && src[base + drop * stride]) {
                    count--;
                }
                out[base + i * stride] = erode ? count == 2 * r + 1 : count > 0;
            }
        }
        return out;
    }
}
