package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.global.opencv_ximgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.bytedeco.opencv.opencv_core.Size;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.wormsim.base.BinaryImage;
import org.wormsim.video.MatImages;

/**
 * {@link Thinning}'s hand-written passes give OpenCV's results pixel for pixel, each and composed: passes 1–2
 * ({@link ParallelThinning}) those of {@code ximgproc.thinning}, pass 3 ({@link Thinning#removeStairs})
 * those of the four {@code morphologyEx(MORPH_HITMISS)} transforms, on worm-like bands of every width
 * and curvature, coils with holes, touching bodies, blobs and noise.
 */
class ThinningTest {
    private static byte[] opencv(Mat m, Thinning.Algorithm a) {
        try (Mat out = new Mat()) {
            opencv_ximgproc.thinning(m, out, a.opencv());
            byte[] p = MatImages.bytes(out);
            for (int i = 0; i < p.length; i++) {
                p[i] = (byte) (p[i] == 0 ? 0 : 1);
            }
            return p;
        }
    }

    private static byte[] ours(Mat m, Thinning.Algorithm a) {
        byte[] p = MatImages.bytes(m);
        new ParallelThinning(a).apply(p, m.cols(), m.rows());
        return p;
    }

    private static Mat worm(SplittableRandom r, int w, int h) {
        Mat m = new Mat(h, w, opencv_core.CV_8UC1, new Scalar(0.0));
        double radius = 1 + r.nextDouble() * 12;
        double amp = r.nextDouble() * h / 3;
        double wave = 40 + r.nextDouble() * 200;
        double phase = r.nextDouble() * 6.3;
        for (int x = (int) radius + 2; x < w - radius - 2; x++) {
            double y = h / 2.0 + amp * Math.sin(2 * Math.PI * x / wave + phase);
            double rad = radius * Math.min(1, Math.min(x, w - x) / 30.0) + 0.5;
            try (Point c = new Point(x, (int) Math.round(y)); Scalar one = new Scalar(255.0)) {
                opencv_imgproc.circle(m, c, (int) Math.round(rad), one, -1, opencv_imgproc.LINE_8, 0);
            }
        }
        return m;
    }

    private static Mat blobs(SplittableRandom r, int w, int h) {
        Mat m = new Mat(h, w, opencv_core.CV_8UC1, new Scalar(0.0));
        for (int k = 0; k < 6; k++) {
            try (Point c = new Point(r.nextInt(w), r.nextInt(h)); Size axes = new Size(2 + r.nextInt(30), 2 + r.nextInt(30));
                    Scalar v = new Scalar(k % 3 == 2 ? 0.0 : 255.0)) {
                opencv_imgproc.ellipse(m, c, axes, r.nextDouble() * 180, 0, 360, v, -1, opencv_imgproc.LINE_8, 0);
            }
        }
        return m;
    }

    private static Mat noise(SplittableRandom r, int w, int h) {
        Mat m = new Mat(h, w, opencv_core.CV_8UC1);
        byte[] p = new byte[w * h];
        for (int i = 0; i < p.length; i++) {
            p[i] = (byte) (r.nextDouble() < 0.55 ? 255 : 0);
        }
        m.data().put(p);
        return m;
    }

    private static Mat coil(int w, int h, int thickness) {
        Mat m = new Mat(h, w, opencv_core.CV_8UC1, new Scalar(0.0));
        try (Point c = new Point(w / 2, h / 2); Size axes = new Size(w / 3, h / 3); Scalar v = new Scalar(255.0)) {
            opencv_imgproc.ellipse(m, c, axes, 0, 0, 330, v, thickness, opencv_imgproc.LINE_8, 0);
        }
        return m;
    }

    @ParameterizedTest
    @EnumSource(Thinning.Algorithm.class)
    void givesOpenCvsThinningPixelForPixel(Thinning.Algorithm a) {
        SplittableRandom r = new SplittableRandom(7);
        int shapes = 0;
        for (int k = 0; k < 40; k++) {
            int w = 20 + r.nextInt(260);
            int h = 20 + r.nextInt(160);
            for (Mat m : new Mat[] {worm(r, w, h), blobs(r, w, h), noise(r, Math.min(w, 60), Math.min(h, 60)),
                coil(w, h, 1 + r.nextInt(20))}) {
                try (m) {
                    byte[] expected = opencv(m, a);
                    assertArrayEquals(expected, ours(m, a), "shape " + shapes + " (" + w + "×" + h + ")");
                    shapes++;
                }
            }
        }
        assertTrue(shapes == 160);
    }

    private static byte[] opencvStairs(Mat thin) {
        try (Mat t = thin.clone(); Mat hits = new Mat()) {
            for (int[] k : Thinning.STAIRS) {
                try (Mat kernel = new Mat(3, 3, opencv_core.CV_32S)) {
                    kernel.data().put(ints(k));
                    opencv_imgproc.morphologyEx(t, hits, opencv_imgproc.MORPH_HITMISS, kernel);
                    opencv_core.subtract(t, hits, t);
                }
            }
            byte[] p = MatImages.bytes(t);
            for (int i = 0; i < p.length; i++) {
                p[i] = (byte) (p[i] == 0 ? 0 : 1);
            }
            return p;
        }
    }

    private static byte[] ints(int[] k) {
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(4 * k.length).order(java.nio.ByteOrder.nativeOrder());
        for (int v : k) {
            b.putInt(v);
        }
        return b.array();
    }

    @ParameterizedTest
    @EnumSource(Thinning.Algorithm.class)
    void removesStairsAsOpenCvsHitOrMissTransformsDo(Thinning.Algorithm a) {
        SplittableRandom r = new SplittableRandom(11);
        for (int k = 0; k < 60; k++) {
            int w = 20 + r.nextInt(200);
            int h = 20 + r.nextInt(120);
            Mat shape = k % 3 == 0 ? noise(r, Math.min(w, 50), Math.min(h, 50)) : k % 3 == 1 ? worm(r, w, h) : coil(w, h, 1 + r.nextInt(9));
            try (shape; Mat thin = new Mat()) {
                opencv_core.copyMakeBorder(shape, thin, 1, 1, 1, 1, opencv_core.BORDER_CONSTANT, new Scalar(0.0));
                opencv_ximgproc.thinning(thin, thin, a.opencv());
                byte[] expected = opencvStairs(thin);
                byte[] ours = MatImages.bytes(thin);
                for (int i = 0; i < ours.length; i++) {
                    ours[i] = (byte) (ours[i] == 0 ? 0 : 1);
                }
                Thinning.removeStairs(ours, thin.cols(), thin.rows());
                assertArrayEquals(expected, ours, "shape " + k);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(Thinning.Algorithm.class)
    void triplePassGivesOpenCvsThinningThenHitOrMissPixelForPixel(Thinning.Algorithm a) {
        SplittableRandom r = new SplittableRandom(13);
        Thinning thinning = new Thinning(new Thinning.Settings(a));
        for (int k = 0; k < 60; k++) {
            int w = 20 + r.nextInt(200);
            int h = 20 + r.nextInt(120);
            Mat shape = k % 3 == 0 ? blobs(r, w, h) : k % 3 == 1 ? worm(r, w, h) : coil(w, h, 1 + r.nextInt(20));
            try (shape; Mat thin = new Mat(); Scalar zero = new Scalar(0.0)) {
                opencv_core.copyMakeBorder(shape, thin, 1, 1, 1, 1, opencv_core.BORDER_CONSTANT, zero);
                opencv_ximgproc.thinning(thin, thin, a.opencv());
                byte[] padded = opencvStairs(thin);
                byte[] expected = new byte[w * h];
                for (int y = 0; y < h; y++) {
                    System.arraycopy(padded, (y + 1) * (w + 2) + 1, expected, y * w, w);
                }
                BinaryImage line = thinning.line(shape);
                byte[] ours = new byte[w * h];
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        ours[y * w + x] = (byte) (line.get(x, y) ? 1 : 0);
                    }
                }
                assertArrayEquals(expected, ours, "shape " + k + " (" + w + "×" + h + ")");
            }
        }
    }
}
