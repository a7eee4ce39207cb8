package org.wormsim.analyzer;

/**
 * Connected-component labeling of the pixels equal to a given value, by breadth-first flood fill
 * (one pass per component, linear in the pixel count; Rosenfeld &amp; Pfaltz 1966 give the classic
 * two-pass alternative). 8-connectivity for foreground, 4 for background keeps the two consistent
 * (a digital Jordan curve: Rosenfeld 1970).
 */
final class ComponentLabeling {
    /** Labels per pixel (0 = not of the value, 1 … n), and each label's size (index 0 unused). */
    record Labels(int[] label, int[] size, int count) {
        /** The label with the most pixels, or 0 when there is none. */
        int largest() {
            int best = 0;
            for (int i = 1; i <= count; i++) {
                if (best == 0 || size[i] > size[best]) {
                    best = i;
                }
            }
            return best;
        }
    }

    private ComponentLabeling() {
    }

    private static int visit(boolean[] px, int[] label, int[] queue, int tail, boolean value, int n, boolean inside,
            int j) {
        if (inside && px[j] == value && label[j] == 0) {
            label[j] = n;
            queue[tail++] = j;
        }
        return tail;
    }

    static Labels label(boolean[] px, int w, int h, boolean value, boolean eight) {
        int[] label = new int[px.length];
        int[] queue = new int[px.length];
        int[] sizes = new int[16];
        int n = 0;
        for (int start = 0; start < px.length; start++) {
            if (px[start] != value || label[start] != 0) {
                continue;
            }
            n++;
            if (n >= sizes.length) {
                sizes = java.util.Arrays.copyOf(sizes, sizes.length * 2);
            }
            int head = 0;
            int tail = 0;
            queue[tail++] = start;
            label[start] = n;
            while (head < tail) {
                int i = queue[head++];
                int x = i % w;
                boolean l = x > 0;
                boolean r = x < w - 1;
                boolean u = i >= w;
                boolean d = i < px.length - w;
                tail = visit(px, label, queue, tail, value, n, l, i - 1);
                tail = visit(px, label, queue, tail, value, n, r, i + 1);
                tail = visit(px, label, queue, tail, value, n, u, i - w);
                tail = visit(px, label, queue, tail, value, n, d, i + w);
                if (eight) {
                    tail = visit(px, label, queue, tail, value, n, u && l, i - w - 1);
                    tail = visit(px, label, queue, tail, value, n, u && r, i - w + 1);
                    tail = visit(px, label, queue, tail, value, n, d && l, i + w - 1);
                    tail = visit(px, label, queue, tail, value, n, d && r, i + w + 1);
                }
            }
            sizes[n] = tail;
        }
        return new Labels(label, sizes, n);
    }
}
