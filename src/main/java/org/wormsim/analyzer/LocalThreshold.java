package org.wormsim.analyzer;

import org.wormsim.model.ConfigException;

/**
 * The 3×3 local rule of SPEC §6, after the original WormAnalyzer: a pixel is worm when its 3×3
 * neighbourhood is darker than the estimated background, or when the neighbourhood's intensity
 * standard deviation is high compared with the image's noise level while its mean lies below the
 * background (an edge on the dark side). Background B and noise σ come from {@link Background}
 * (median and 1.4826 × median absolute deviation), σ floored at {@code minNoise}.
 * Formally, with m, s the mean and standard deviation of the 3×3 neighbourhood:
 * worm ⇔ m &lt; B − darkSigmas·σ ∨ (s &gt; edgeSigmas·σ ∧ m &lt; B).
 */
public final class LocalThreshold implements Thresholder {
    /**
     * @param darkSigmas how many noise σ below the background a neighbourhood mean must lie, &gt; 0
     * @param edgeSigmas neighbourhood standard deviation, in noise σ, that marks an edge, &gt; 0
     * @param minNoise floor of the noise estimate, gray levels, &gt; 0
     */
    public record Settings(double darkSigmas, double edgeSigmas, double minNoise) {
        public Settings {
            positive("darkSigmas", darkSigmas);
            positive("edgeSigmas", edgeSigmas);
            positive("minNoise", minNoise);
        }
    }

    private final Settings settings;

    public LocalThreshold(Settings settings) {
        this.settings = settings;
    }

    @Override
    public BinaryImage apply(GrayImage img, Background bg) {
        int w = img.width();
        int h = img.height();
        byte[] p = img.raw();
        int median = bg.median();
        double sigma = Math.max(settings.minNoise(), bg.sigma());
        double dark = median - settings.darkSigmas() * sigma;
        double edgeVar = Math.pow(settings.edgeSigmas() * sigma, 2);
        // column sums of v and v² over 3 rows, then 3 columns
        boolean[] out = new boolean[w * h];
        int[] cs = new int[w];
        int[] cs2 = new int[w];
        int[] cn = new int[w];
        for (int y = 0; y < h; y++) {
            int y0 = Math.max(0, y - 1);
            int y1 = Math.min(h - 1, y + 1);
            for (int x = 0; x < w; x++) {
                int s = 0;
                int s2 = 0;
                for (int yy = y0; yy <= y1; yy++) {
                    int v = p[yy * w + x] & 0xFF;
                    s += v;
                    s2 += v * v;
                }
                cs[x] = s;
                cs2[x] = s2;
                cn[x] = y1 - y0 + 1;
            }
            for (int x = 0; x < w; x++) {
                int x0 = Math.max(0, x - 1);
                int x1 = Math.min(w - 1, x + 1);
                int s = 0;
                int s2 = 0;
                int n = 0;
                for (int xx = x0; xx <= x1; xx++) {
                    s += cs[xx];
                    s2 += cs2[xx];
                    n += cn[xx];
                }
                double m = (double) s / n;
                double var = (double) s2 / n - m * m;
                out[y * w + x] = m < dark || (var > edgeVar && m < median);
            }
        }
        return BinaryImage.wrap(w, h, out);
    }

    static void positive(String field, double v) {
        if (!(v > 0) || !Double.isFinite(v)) {
            throw new ConfigException(field, "must be a finite number > 0, got " + v);
        }
    }
}
