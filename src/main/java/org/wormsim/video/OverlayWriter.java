package org.wormsim.video;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import org.bytedeco.ffmpeg.global.avcodec;
import org.bytedeco.ffmpeg.global.avutil;
import org.bytedeco.javacv.FFmpegFrameRecorder;
import org.bytedeco.javacv.OpenCVFrameConverter;
import org.bytedeco.opencv.global.opencv_imgcodecs;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Point;
import org.bytedeco.opencv.opencv_core.Scalar;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.BinaryImage;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.Spine;

/**
 * Writes "what the analyzer saw": each ROI frame in gray with the worm mask's outline (green), the
 * pruned centre line (red), its two endpoints (blue circles) and the frame's status. Either an
 * MJPEG AVI (one size for all frames) or a folder of PNGs; both are written under a temporary name
 * and moved into place by {@link #commit()}, and deleted by {@link #close()} otherwise.
 */
public final class OverlayWriter implements AutoCloseable {
    private final Path target;
    private final Path temp;
    private final boolean png;
    private final double fps;
    private final Box roi;
    private final OpenCVFrameConverter.ToMat converter = new OpenCVFrameConverter.ToMat();
    private FFmpegFrameRecorder recorder;
    private int written;
    private boolean committed;

    /**
     * @param target the AVI file or PNG folder to create
     * @param png a PNG folder (true) or an MJPEG AVI (false)
     * @param fps frame rate of the AVI
     * @param roi the ROI, to place full-frame paths on the ROI image
     */
    public OverlayWriter(Path target, boolean png, double fps, Box roi) throws IOException {
        this.target = target;
        this.png = png;
        this.fps = fps;
        this.roi = roi;
        Path dir = target.toAbsolutePath().getParent();
        Files.createDirectories(dir);
        this.temp = png ? Files.createTempDirectory(dir, "." + target.getFileName() + ".")
                : dir.resolve("." + target.getFileName() + "." + ProcessHandle.current().pid() + ".part.avi");
    }

    /**
     * Draws and appends one frame.
     *
     * @param index the frame's index in its source, printed on it
     * @param image the ROI's pixels, or null when the frame failed to decode
     * @param mask the worm mask, or null when no worm was found
     * @param maskBox where {@code mask} lies in the ROI image, or null with it
     * @param pathPx the centre line in full-frame pixels, or null when there is none
     * @param status the frame's status, printed beside its index
     */
    public void write(int index, GrayImage image, BinaryImage mask, Box maskBox, Spine pathPx, String status)
            throws IOException {
        try (Mat bgr = background(image)) {
            boolean fitted = FrameStatus.COILED.token().equals(status) || FrameStatus.REFITTED.token().equals(status);
            draw(bgr, mask, maskBox, pathPx, fitted);
            finish(bgr, index, index + " " + status);
        }
    }

    /**
     * One worm of a plate in a frame: its track id, mask (or null) where {@code maskBox} says, centre
     * line in full-frame px (or null) and status.
     */
    public record Worm(int id, BinaryImage mask, Box maskBox, Spine pathPx, FrameStatus status) {
    }

    /**
     * Draws and appends one frame of a plate: each worm's outline and centre line in its own colour
     * ({@link #colour}), its id beside it, and the frame's index with the number of worms.
     */
    public void writePlate(int index, GrayImage image, java.util.List<Worm> worms) throws IOException {
        try (Mat bgr = background(image)) {
            for (Worm wm : worms) {
                int[] c = colour(wm.id());
                drawPlate(bgr, wm, c);
            }
            finish(bgr, index, index + " " + worms.size() + (worms.size() == 1 ? " worm" : " worms"));
        }
    }

    /**
     * The colour of track {@code id}, blue-green-red 0–255: hues a golden angle apart, so that
     * neighbouring ids differ and any number of ids get colours.
     */
    public static int[] colour(int id) {
        double h = (id * 0.618033988749895) % 1.0 * 6;
        int i = (int) h;
        double f = h - i;
        double v = 255;
        double p = v * 0.25;
        double q = v * (1 - 0.75 * f);
        double t = v * (0.25 + 0.75 * f);
        double[] rgb = switch (i) {
            case 0 -> new double[] {v, t, p};
            case 1 -> new double[] {q, v, p};
            case 2 -> new double[] {p, v, t};
            case 3 -> new double[] {p, q, v};
            case 4 -> new double[] {t, p, v};
            default -> new double[] {v, p, q};
        };
        return new int[] {(int) rgb[2], (int) rgb[1], (int) rgb[0]};
    }

    private void drawPlate(Mat bgr, Worm wm, int[] c) {
        org.bytedeco.javacpp.indexer.UByteIndexer ix = bgr.createIndexer();
        BinaryImage m = wm.mask();
        Box b = wm.maskBox();
        Spine p = wm.pathPx();
        try {
            for (int y = 0; m != null && y < m.height(); y++) {
                for (int x = 0; x < m.width(); x++) {
                    if (m.get(x, y) && (!m.get(x - 1, y) || !m.get(x + 1, y) || !m.get(x, y - 1) || !m.get(x, y + 1))) {
                        put(ix, b.x() + x, b.y() + y, c[0], c[1], c[2]);
                    }
                }
            }
            for (int i = 0; p != null && i < p.size(); i++) {
                put(ix, (int) Math.round(p.x(i)) - roi.x(), (int) Math.round(p.y(i)) - roi.y(), c[0], c[1], c[2]);
            }
        } finally {
            ix.close();
        }
        int lx = b != null ? b.x() : p != null ? (int) Math.round(p.x(0)) - roi.x() : -1;
        int ly = b != null ? b.y() - 2 : p != null ? (int) Math.round(p.y(0)) - roi.y() - 2 : -1;
        if (lx < 0 && ly < 0) {
            return;
        }
        String label = wm.id() + (wm.status() == FrameStatus.OK ? "" : " " + wm.status().token());
        try (Point org = new Point(Math.max(0, lx), Math.max(10, ly)); Scalar col = new Scalar(c[0], c[1], c[2], 0)) {
            opencv_imgproc.putText(bgr, label, org, opencv_imgproc.FONT_HERSHEY_PLAIN, 0.9, col);
        }
    }

    /** The ROI frame in grey as a BGR Mat (black when it failed to decode). */
    private Mat background(GrayImage image) {
        int w = image != null ? image.width() : roi.w();
        int h = image != null ? image.height() : roi.h();
        Mat bgr = new Mat();
        try (Mat gray = image != null ? MatImages.toMat(image) : new Mat(h, w, org.bytedeco.opencv.global.opencv_core.CV_8UC1,
                new Scalar(0))) {
            opencv_imgproc.cvtColor(gray, bgr, opencv_imgproc.COLOR_GRAY2BGR);
        }
        return bgr;
    }

    /** Prints {@code text} at the top left and appends the frame. */
    private void finish(Mat bgr, int index, String text) throws IOException {
        double scale = Math.max(0.5, Math.min(1.0, bgr.cols() / 400.0));
        try (Point org = new Point(2, (int) Math.round(12 * scale) + 1); Scalar yellow = new Scalar(0, 255, 255, 0)) {
            opencv_imgproc.putText(bgr, text, org, opencv_imgproc.FONT_HERSHEY_PLAIN, scale, yellow);
        }
        if (png) {
            Path f = temp.resolve(String.format("%06d.png", index));
            if (!opencv_imgcodecs.imwrite(f.toString(), bgr)) {
                throw new IOException(f + ": cannot write overlay PNG");
            }
        } else {
            record(bgr);
        }
        written++;
    }

    private void record(Mat bgr) throws IOException {
        try {
            if (recorder == null) {
                recorder = new FFmpegFrameRecorder(temp.toFile(), bgr.cols(), bgr.rows());
                recorder.setFormat("avi");
                recorder.setVideoCodec(avcodec.AV_CODEC_ID_MJPEG);
                recorder.setPixelFormat(avutil.AV_PIX_FMT_YUVJ420P);
                recorder.setFrameRate(fps);
                recorder.setVideoQuality(3);
                recorder.start();
            }
            if (bgr.cols() != recorder.getImageWidth() || bgr.rows() != recorder.getImageHeight()) {
                // the encoder rounds odd sizes up: pad with black rather than rescale
                try (Mat padded = new Mat(); Scalar black = new Scalar(0, 0, 0, 0)) {
                    org.bytedeco.opencv.global.opencv_core.copyMakeBorder(bgr, padded, 0,
                            Math.max(0, recorder.getImageHeight() - bgr.rows()), 0,
                            Math.max(0, recorder.getImageWidth() - bgr.cols()),
                            org.bytedeco.opencv.global.opencv_core.BORDER_CONSTANT, black);
                    recorder.record(converter.convert(padded));
                }
            } else {
                recorder.record(converter.convert(bgr));
            }
        } catch (FFmpegFrameRecorder.Exception e) {
            throw new IOException(target + ": cannot encode overlay video: " + e.getMessage(), e);
        }
    }

    /** The mask's outline in green, the centre line in red (a fitted pose, {@code fitted}, in magenta), its ends in blue. */
    private void draw(Mat bgr, BinaryImage m, Box b, Spine p, boolean fitted) {
        org.bytedeco.javacpp.indexer.UByteIndexer ix = bgr.createIndexer();
        try {
            if (m != null) {
                for (int y = 0; y < m.height(); y++) {
                    for (int x = 0; x < m.width(); x++) {
                        if (m.get(x, y) && (!m.get(x - 1, y) || !m.get(x + 1, y) || !m.get(x, y - 1) || !m.get(x, y + 1))) {
                            put(ix, b.x() + x, b.y() + y, 0, 220, 0);
                        }
                    }
                }
            }
            if (p != null) {
                for (int i = 0; i < p.size(); i++) {
                    put(ix, (int) Math.round(p.x(i)) - roi.x(), (int) Math.round(p.y(i)) - roi.y(), fitted ? 255 : 0, 0, 255);
                }
            }
        } finally {
            ix.close();
        }
        if (p != null) {
            for (int i : new int[] {0, p.size() - 1}) {
                try (Point c = new Point((int) Math.round(p.x(i)) - roi.x(), (int) Math.round(p.y(i)) - roi.y());
                        Scalar blue = new Scalar(255, 80, 0, 0)) {
                    opencv_imgproc.circle(bgr, c, 3, blue);
                }
            }
        }
    }

    private static void put(org.bytedeco.javacpp.indexer.UByteIndexer ix, int x, int y, int bl, int g, int r) {
        if (x >= 0 && y >= 0 && y < ix.size(0) && x < ix.size(1)) {
            ix.put(y, x, 0, bl);
            ix.put(y, x, 1, g);
            ix.put(y, x, 2, r);
        }
    }

    /** Finishes the output and moves it into place. */
    public void commit() throws IOException {
        if (recorder != null) {
            try {
                recorder.stop();
                recorder.release();
            } catch (FFmpegFrameRecorder.Exception e) {
                throw new IOException(target + ": cannot finish overlay video: " + e.getMessage(), e);
            }
            recorder = null;
        }
        if (written == 0) {
            return;
        }
        VideoSink.requireNotCutShort(temp, target);
        AtomicFile.deleteTree(target);
        try {
            Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temp, target);
        }
        committed = true;
    }

    @Override
    public void close() throws IOException {
        if (recorder != null) {
            try {
                recorder.release();
            } catch (FFmpegFrameRecorder.Exception e) {
                // released either way
            }
        }
        if (!committed) {
            AtomicFile.deleteTree(temp);
        }
    }

}
