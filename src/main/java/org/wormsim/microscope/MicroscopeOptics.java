package org.wormsim.microscope;

import java.util.SplittableRandom;
import org.wormsim.base.GrayImage;

/**
 * What a stereomicroscope and its camera do to the rendered scene, applied on the CPU to each raw
 * frame of a {@link TopDownRenderer}: optical blur (separable Gaussian, {@code blurSigmaPx}),
 * uneven illumination (a radial fall-off of {@code vignette} at the corners plus a linear tilt of
 * {@code tilt} across the image, its direction from the seed), and sensor noise (Gaussian,
 * {@code noiseSigma} grey levels). Deterministic: the noise of frame k depends only on the seed
 * and k, not on threads or timing.
 */
public final class MicroscopeOptics {
    private static final int NOISE_TABLE = 1 << 16;
    private final double blurSigmaPx;
    private final double noiseSigma;
    private final double vignette;
    private final double tilt;
    private final long seed;
    private final double[] kernel;
    /** Gaussian deviates × noiseSigma, drawn once from the seed; each pixel picks one at random. */
    private final float[] noise;
    private float[] illumination;
    private int illumW;
    private int illumH;

    /**
     * @param blurSigmaPx blur, px ≥ 0 (0: none)
     * @param noiseSigma sensor noise, grey levels ≥ 0
     * @param vignette relative darkening at the image corners, in [0, 1)
     * @param tilt relative brightness change from one side to the other, in [0, 1)
     * @param seed seeds the tilt direction and the noise
     */
    public MicroscopeOptics(double blurSigmaPx, double noiseSigma, double vignette, double tilt, long seed) {
        if (!(blurSigmaPx >= 0 && noiseSigma >= 0 && vignette >= 0 && vignette < 1 && tilt >= 0 && tilt < 1)) {
            throw new IllegalArgumentException("optics out of range: blur " + blurSigmaPx + ", noise " + noiseSigma
                    + ", vignette " + vignette + ", tilt " + tilt);
        }
        this.blurSigmaPx = blurSigmaPx;
        this.noiseSigma = noiseSigma;
        this.vignette = vignette;
        this.tilt = tilt;
        this.seed = seed;
        this.kernel = gaussian(blurSigmaPx);
        this.noise = new float[NOISE_TABLE];
        SplittableRandom rnd = new SplittableRandom(~seed);
        for (int i = 0; i < NOISE_TABLE; i++) {
            noise[i] = (float) (noiseSigma * gauss(rnd));
        }
    }

    /** The defaults of {@code wormsim render}: a slightly soft, slightly noisy, unevenly lit field. */
    public static MicroscopeOptics standard(long seed) {
        return of(Appearance.standard(), seed);
    }

    /** The standard blur and noise with the illumination of {@code a}. */
    public static MicroscopeOptics of(Appearance a, long seed) {
        return new MicroscopeOptics(1.2, 4.0, a.vignette(), a.tilt(), seed);
    }

    public double blurSigmaPx() {
        return blurSigmaPx;
    }

    public double noiseSigma() {
        return noiseSigma;
    }

    public double vignette() {
        return vignette;
    }

    public double tilt() {
        return tilt;
    }

    /** The microscope image of {@code frame}, the {@code index}-th of its clip. Not thread-safe. */
    public GrayImage apply(GrayImage frame, int index) {
        int w = frame.width();
        int h = frame.height();
        byte[] src = frame.toArray();
        float[] a = new float[w * h];
        for (int i = 0; i < a.length; i++) {
            a[i] = src[i] & 0xff;
        }
        if (kernel.length > 1) {
            a = blur(a, w, h);
        }
        float[] light = illumination(w, h);
        SplittableRandom rnd = new SplittableRandom(seed * 0x9E3779B97F4A7C15L + index);
        byte[] out = new byte[w * h];
        long bits = 0;
        for (int i = 0; i < out.length; i++) {
            float v = a[i] * light[i];
            if (noiseSigma > 0) {
                if ((i & 3) == 0) {
                    bits = rnd.nextLong();
                }
                v += noise[(int) (bits >>> (16 * (i & 3))) & (NOISE_TABLE - 1)];
            }
            int g = (int) (v + 0.5f);
            out[i] = (byte) (g < 0 ? 0 : Math.min(255, g));
        }
        return GrayImage.wrap(w, h, out);
    }

    private float[] blur(float[] a, int w, int h) {
        int r = kernel.length / 2;
        float[] k = new float[kernel.length];
        for (int i = 0; i < k.length; i++) {
            k[i] = (float) kernel[i];
        }
        float[] line = new float[Math.max(w, h) + 2 * r];
        float[] tmp = new float[a.length];
        for (int y = 0; y < h; y++) {
            int row = y * w;
            for (int i = 0; i < line.length && i < w + 2 * r; i++) {
                line[i] = a[row + Math.min(w - 1, Math.max(0, i - r))];
            }
            for (int x = 0; x < w; x++) {
                float s = 0;
                for (int t = 0; t < k.length; t++) {
                    s += k[t] * line[x + t];
                }
                tmp[row + x] = s;
            }
        }
        float[] out = new float[a.length];
        float[] acc = new float[w];
        for (int y = 0; y < h; y++) {
            java.util.Arrays.fill(acc, 0f);
            for (int t = 0; t < k.length; t++) {
                int src = Math.min(h - 1, Math.max(0, y + t - r)) * w;
                float kt = k[t];
                for (int x = 0; x < w; x++) {
                    acc[x] += kt * tmp[src + x];
                }
            }
            System.arraycopy(acc, 0, out, y * w, w);
        }
        return out;
    }

    private float[] illumination(int w, int h) {
        if (illumination != null && illumW == w && illumH == h) {
            return illumination;
        }
        SplittableRandom rnd = new SplittableRandom(seed);
        double dir = rnd.nextDouble(2 * Math.PI);
        double ox = 0.15 * (rnd.nextDouble() - 0.5);
        double oy = 0.15 * (rnd.nextDouble() - 0.5);
        float[] f = new float[w * h];
        double cx = (w - 1) / 2.0;
        double cy = (h - 1) / 2.0;
        double rmax2 = cx * cx + cy * cy;
        double half = Math.max(w, h) / 2.0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double dx = x - cx - ox * w;
                double dy = y - cy - oy * h;
                double radial = 1 - vignette * (dx * dx + dy * dy) / rmax2;
                double lin = 1 + tilt / 2 * ((x - cx) * Math.cos(dir) + (y - cy) * Math.sin(dir)) / half;
                f[y * w + x] = (float) (radial * lin);
            }
        }
        illumination = f;
        illumW = w;
        illumH = h;
        return f;
    }

    private static double[] gaussian(double sigma) {
        if (sigma <= 0) {
            return new double[] {1};
        }
        int r = (int) Math.ceil(3 * sigma);
        double[] k = new double[2 * r + 1];
        double s = 0;
        for (int i = -r; i <= r; i++) {
            k[i + r] = Math.exp(-i * i / (2 * sigma * sigma));
            s += k[i + r];
        }
        for (int i = 0; i < k.length; i++) {
            k[i] /= s;
        }
        return k;
    }

    /** A standard normal deviate (Box–Muller; SplittableRandom has no nextGaussian in Java 17). */
    private static double gauss(SplittableRandom rnd) {
        double u = 1 - rnd.nextDouble();
        double v = rnd.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }
}
