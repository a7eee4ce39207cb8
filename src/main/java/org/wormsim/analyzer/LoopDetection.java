package org.wormsim.analyzer;

/**
 * Tells a coiled worm (its body encloses a patch of agar) from a worm whose bright core or noise
 * left small holes: a hole counts as enclosed agar when some hole pixel lies at least
 * {@code minHoleRadiusPx} steps (chessboard distance) from every worm pixel.
 */
public final class LoopDetection {
    /** @param minHoleRadiusPx inscribed radius of a hole that makes a loop, px, ≥ 1 */
    public record Settings(int minHoleRadiusPx) {
        public Settings {
            if (minHoleRadiusPx < 1) {
                throw new org.wormsim.model.ConfigException("minHoleRadiusPx", "must be >= 1, got " + minHoleRadiusPx);
            }
        }
    }

    private final Settings settings;

    public LoopDetection(Settings settings) {
        this.settings = settings;
    }

    /** True when {@code filled} (the worm with holes filled) has a hole in {@code worm} that is a loop. */
    public boolean apply(BinaryImage worm, BinaryImage filled) {
        int w = worm.width();
        int h = worm.height();
        int[] dist = new int[w * h];
        int[] queue = new int[w * h];
        int head = 0;
        int tail = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                if (filled.get(x, y) && !worm.get(x, y)) {
                    dist[i] = Integer.MAX_VALUE;
                } else if (worm.get(x, y)) {
                    queue[tail++] = i;
                }
            }
        }
        while (head < tail) {
            int i = queue[head++];
            int x = i % w;
            int y = i / w;
            for (int dy = -1; dy <= 1; dy++) {
                for (int dx = -1; dx <= 1; dx++) {
                    int xx = x + dx;
                    int yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) {
                        continue;
                    }
                    int j = yy * w + xx;
                    if (dist[j] == Integer.MAX_VALUE) {
                        dist[j] = dist[i] + 1;
                        if (dist[j] >= settings.minHoleRadiusPx()) {
                            return true;
                        }
                        queue[tail++] = j;
                    }
                }
            }
        }
        return false;
    }
}
