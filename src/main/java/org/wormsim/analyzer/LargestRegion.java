package org.wormsim.analyzer;

/**
 * Keeps only the largest 8-connected region of set (dark) pixels: the worm. Labels come in scan
 * order, so the winner is picked by area; ties go to the region met first in scan order.
 */
public final class LargestRegion {
    /** The set pixels of the largest region; an empty image when nothing is set. */
    public BinaryImage apply(BinaryImage in) {
        int w = in.width();
        int h = in.height();
        boolean[] px = in.raw();
        ComponentLabeling.Labels l = ComponentLabeling.label(px, w, h, true, true);
        int keep = l.largest();
        boolean[] out = new boolean[px.length];
        if (keep != 0) {
            int[] lab = l.label();
            for (int i = 0; i < out.length; i++) {
                out[i] = lab[i] == keep;
            }
        }
        return BinaryImage.wrap(w, h, out);
    }
}
