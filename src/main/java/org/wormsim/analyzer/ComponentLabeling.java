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
                int y = i / w;
                for (int dy = -1; dy <= 1; dy++) {
                    int yy = y + dy;
                    if (yy < 0 || yy >= h) {
                        continue;
                    }
                    for (int dx = -1; dx <= 1; dx++) {
                        int xx = x + dx;
                        if (xx < 0 || xx >= w || (dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) {
                            continue;
                        }
                        int j = yy * w + xx;
                        if (px[j] == value && label[j] == 0) {
                            label[j] = n;
                            queue[tail++] = j;
                        }
                    }
                }
            }
            sizes[n] = tail;
        }
        return new Labels(label, sizes, n);
    }
}
