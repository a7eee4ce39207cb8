package org.wormsim.video;

import org.bytedeco.javacpp.indexer.UByteIndexer;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.analyzer.BinaryImage;
import org.wormsim.analyzer.GrayImage;

/** Conversions between OpenCV {@link Mat}s (8-bit, one channel) and the analyzer's image types. */
final class Mats {
    private Mats() {
    }

    static GrayImage toGray(Mat m) {
        if (m.type() != opencv_core.CV_8UC1) {
            throw new IllegalArgumentException("expected an 8-bit gray Mat, got type " + m.type());
        }
        int w = m.cols();
        int h = m.rows();
        byte[] p = bytes(m);
        return GrayImage.wrap(w, h, p);
    }

    static Mat fromGray(GrayImage g) {
        Mat m = new Mat(g.height(), g.width(), opencv_core.CV_8UC1);
        byte[] p = g.toArray();
        m.data().put(p);
        return m;
    }

    static BinaryImage toBinary(Mat m) {
        int w = m.cols();
        int h = m.rows();
        byte[] p = bytes(m);
        boolean[] s = new boolean[w * h];
        for (int i = 0; i < s.length; i++) {
            s[i] = p[i] != 0;
        }
        return BinaryImage.wrap(w, h, s);
    }

    /** The pixels of an 8-bit single-channel Mat, row by row (copied; the Mat may be a ROI view). */
    private static byte[] bytes(Mat m) {
        int w = m.cols();
        int h = m.rows();
        byte[] p = new byte[w * h];
        if (m.isContinuous()) {
            m.data().get(p);
            return p;
        }
        try (UByteIndexer ix = m.createIndexer()) {
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    p[y * w + x] = (byte) ix.get(y, x);
                }
            }
        }
        return p;
    }
}
