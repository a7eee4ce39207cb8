package org.wormsim.video;

import org.bytedeco.javacpp.IntPointer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.GrayImage;

/**
 * Copies between the heap images every layer shares ({@link GrayImage}, {@link BinaryImage}) and
 * 8-bit single-channel OpenCV {@link Mat}s, the form the decoders, the encoders and the analyzer's
 * stages work on. Every Mat returned is new and owned by the caller, who closes it.
 */
public final class MatImages {
    private MatImages() {
    }

    /** A new 8-bit single-channel Mat holding {@code image}'s pixels. */
    public static Mat toMat(GrayImage image) {
        Mat m = new Mat(image.height(), image.width(), opencv_core.CV_8UC1);
        m.data().put(image.toArray());
        return m;
    }

    /** A copy of an 8-bit single-channel Mat (which may be a view into a larger one). */
    public static GrayImage gray(Mat m) {
        if (m.type() != opencv_core.CV_8UC1) {
            throw new IllegalArgumentException("expected an 8-bit gray Mat, got type " + m.type());
        }
        return GrayImage.wrap(m.cols(), m.rows(), bytes(m));
    }

    /** A new 8-bit Mat, 255 where {@code image} is set and 0 elsewhere. */
    public static Mat toMat(BinaryImage image) {
        byte[] p = new byte[image.width() * image.height()];
        for (int y = 0, i = 0; y < image.height(); y++) {
            for (int x = 0; x < image.width(); x++, i++) {
                p[i] = image.get(x, y) ? (byte) 255 : 0;
            }
        }
        Mat m = new Mat(image.height(), image.width(), opencv_core.CV_8UC1);
        m.data().put(p);
        return m;
    }

    /** A copy of an 8-bit single-channel Mat: nonzero is set. */
    public static BinaryImage binary(Mat m) {
        if (m.type() != opencv_core.CV_8UC1) {
            throw new IllegalArgumentException("expected an 8-bit binary Mat, got type " + m.type());
        }
        byte[] p = bytes(m);
        boolean[] s = new boolean[p.length];
        for (int i = 0; i < p.length; i++) {
            s[i] = p[i] != 0;
        }
        return BinaryImage.wrap(m.cols(), m.rows(), s);
    }

    /**
     * The coordinates of the nonzero pixels of an 8-bit single-channel Mat, in scan order, as
     * {x, y, x, y, …} ({@code findNonZero}, copied out in one go).
     */
    public static int[] setPixels(Mat m) {
        try (Mat set = new Mat()) {
            opencv_core.findNonZero(m, set);
            int[] xy = new int[2 * set.rows()];
            if (xy.length > 0) {
                try (IntPointer p = new IntPointer(set.data())) {
                    p.get(xy);
                }
            }
            return xy;
        }
    }

    /** The bytes of an 8-bit single-channel Mat, row by row (copied; the Mat may be a view). */
    public static byte[] bytes(Mat m) {
        int w = m.cols();
        int h = m.rows();
        byte[] p = new byte[w * h];
        if (m.isContinuous()) {
            m.data().get(p);
            return p;
        }
        try (Mat c = m.clone()) {
            c.data().get(p);
        }
        return p;
    }
}
