package org.wormsim.analyzer;

/**
 * Fills holes: labels the 4-connected regions of unset (light) pixels, keeps the largest as the
 * background and sets every other pixel, so the worm's bright core or enclosed agar becomes worm.
 */
public final class HoleFilling {
    public BinaryImage apply(BinaryImage in) {
        int w = in.width();
        int h = in.height();
        boolean[] px = in.raw();
        ComponentLabeling.Labels l = ComponentLabeling.label(px, w, h, false, false);
        int background = l.largest();
        int[] lab = l.label();
        boolean[] out = new boolean[px.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = px[i] || lab[i] != background;
        }
        return BinaryImage.wrap(w, h, out);
    }
}
