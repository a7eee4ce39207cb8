package org.wormsim.video;

import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.Set;
import org.bytedeco.ffmpeg.global.avutil;
import org.bytedeco.javacpp.BytePointer;
import org.bytedeco.javacv.FFmpegFrameGrabber;
import org.bytedeco.javacv.Frame;
import org.bytedeco.javacv.FrameGrabber;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.opencv_core.Mat;
import org.bytedeco.opencv.opencv_core.Rect;
import org.wormsim.base.Box;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;

/**
 * Frames of a video file decoded by FFmpeg (JavaCV's {@link FFmpegFrameGrabber}) as 8-bit gray,
 * cropped to the ROI. For YUV-family decoders the luma plane is read as is (limited-range luma
 * stretched to 0–255 on the ROI only, by OpenCV's {@code LUT}), which spares a colour conversion of
 * every full frame; other formats are converted to gray by FFmpeg. A frame that fails to decode is
 * reported as such; after {@value #MAX_CONSECUTIVE_ERRORS} failures in a row, or when the stream ends short of
 * the frame count the container announces, the whole input is rejected as corrupt.
 */
final class VideoFileSource implements FrameSource {
    static final int MAX_CONSECUTIVE_ERRORS = 10;
    /** Decoder formats whose first plane is the luma: their gray image is read without conversion. */
    private static final Set<Integer> Y_PLANE = Set.of(avutil.AV_PIX_FMT_YUV420P, avutil.AV_PIX_FMT_YUVJ420P,
            avutil.AV_PIX_FMT_YUV422P, avutil.AV_PIX_FMT_YUVJ422P, avutil.AV_PIX_FMT_YUV444P, avutil.AV_PIX_FMT_YUVJ444P,
            avutil.AV_PIX_FMT_YUV440P, avutil.AV_PIX_FMT_YUVJ440P, avutil.AV_PIX_FMT_YUV411P, avutil.AV_PIX_FMT_YUV410P,
            avutil.AV_PIX_FMT_NV12, avutil.AV_PIX_FMT_NV21, avutil.AV_PIX_FMT_GRAY8);
    private final Path input;
    private final FFmpegFrameGrabber grabber;
    /** Maps limited-range luma (16–235) to 0–255, or null when the luma is full range already. */
    private final Mat lut;
    private final Box roi;
    private final double fps;
    private final int from;
    private final int to;
    private final int expected;
    /** Whether {@link #expected} is the stream header's count (exact) or FFmpeg's estimate from the duration. */
    private final boolean exact;
    private int nextIndex;
    private int consecutiveErrors;
    private int delivered;

    VideoFileSource(Path input, Box roi, double fps, int from, int to) {
        this.input = input;
        avutil.av_log_set_level(avutil.AV_LOG_QUIET);
        FFmpegFrameGrabber g = start(input, true);
        if (!Y_PLANE.contains(g.getPixelFormat())) {
            close(g);
            g = start(input, false);
            lut = null;
        } else {
            lut = fullRange(g) ? null : limitedToFullRange();
        }
        grabber = g;
        if (!grabber.hasVideo() || grabber.getImageWidth() <= 0 || grabber.getImageHeight() <= 0) {
            closeQuietly();
            throw new InputException(input + ": holds no video stream");
        }
        try {
            FrameLimits.check(input.toString(), grabber.getImageWidth(), grabber.getImageHeight());
            this.roi = FrameSource.checkRoi(input, roi, grabber.getImageWidth(), grabber.getImageHeight());
        } catch (InputException e) {
            closeQuietly();
            throw e;
        }
        double f = Double.isNaN(fps) ? grabber.getFrameRate() : fps;
        if (!(f > 0) || !Double.isFinite(f)) {
            closeQuietly();
            throw new InputException(input + ": the container gives no frame rate; pass --fps");
        }
        this.fps = f;
        this.from = from;
        this.to = to;
        this.expected = announcedFrames(grabber);
        this.exact = headerCount(grabber) > 0;
    }

    /**
     * Starts a grabber: {@code raw} keeps the decoder's own pixel format (the luma plane is the gray
     * image, no colour conversion of the full frame); otherwise FFmpeg converts to 8-bit gray.
     */
    private static FFmpegFrameGrabber start(Path input, boolean raw) {
        FFmpegFrameGrabber g = new FFmpegFrameGrabber(input.toFile());
        if (raw) {
            g.setImageMode(FrameGrabber.ImageMode.RAW);
        } else {
            g.setPixelFormat(avutil.AV_PIX_FMT_GRAY8);
        }
        try {
            g.start();
            return g;
        } catch (Exception | LinkageError e) {
            close(g);
            throw new InputException(input + ": not a video FFmpeg can read (" + ffmpegReason(e) + ")");
        }
    }

    private static boolean fullRange(FFmpegFrameGrabber g) {
        int pf = g.getPixelFormat();
        if (pf == avutil.AV_PIX_FMT_GRAY8 || pf == avutil.AV_PIX_FMT_YUVJ420P || pf == avutil.AV_PIX_FMT_YUVJ422P
                || pf == avutil.AV_PIX_FMT_YUVJ444P || pf == avutil.AV_PIX_FMT_YUVJ440P) {
            return true;
        }
        org.bytedeco.ffmpeg.avformat.AVFormatContext fc = g.getFormatContext();
        int vs = g.getVideoStream();
        return fc != null && vs >= 0 && vs < fc.nb_streams()
                && fc.streams(vs).codecpar().color_range() == avutil.AVCOL_RANGE_JPEG;
    }

    /** The 256-entry table (a 1×256 8-bit Mat for OpenCV's {@code LUT}) taking luma 16–235 to 0–255. */
    private static Mat limitedToFullRange() {
        byte[] t = new byte[256];
        for (int v = 0; v < 256; v++) {
            t[v] = (byte) Math.max(0, Math.min(255, Math.round((v - 16) * 255.0 / 219.0)));
        }
        Mat m = new Mat(1, 256, opencv_core.CV_8UC1);
        m.data().put(t);
        return m;
    }

    private static void close(FFmpegFrameGrabber g) {
        try {
            g.close();
        } catch (Exception e) {
            // released either way
        }
    }

    /** The stream header's frame count (AVI/MP4 store it; it survives truncation), else FFmpeg's estimate. */
    private static int announcedFrames(FFmpegFrameGrabber g) {
        long n = headerCount(g);
        return n > 0 ? (int) n : g.getLengthInVideoFrames();
    }

    private static long headerCount(FFmpegFrameGrabber g) {
        int vs = g.getVideoStream();
        org.bytedeco.ffmpeg.avformat.AVFormatContext fc = g.getFormatContext();
        if (fc != null && vs >= 0 && vs < fc.nb_streams()) {
            long n = fc.streams(vs).nb_frames();
            return n > 0 && n < Integer.MAX_VALUE ? n : 0;
        }
        return 0;
    }

    @Override
    public int width() {
        return grabber.getImageWidth();
    }

    @Override
    public int height() {
        return grabber.getImageHeight();
    }

    @Override
    public Box roi() {
        return roi;
    }

    @Override
    public double nativeFps() {
        return grabber.getFrameRate();
    }

    @Override
    public int expectedFrames() {
        return expected;
    }

    @Override
    public SourceFrame next() {
        while (to < 0 || nextIndex <= to) {
            int index = nextIndex++;
            Frame f;
            try {
                f = grabber.grabImage();
            } catch (Exception e) {
                if (++consecutiveErrors >= MAX_CONSECUTIVE_ERRORS) {
                    throw new InputException(input + ": corrupt video: " + MAX_CONSECUTIVE_ERRORS
                            + " frames in a row fail to decode (last at frame " + index + ": " + oneLine(e) + ")");
                }
                if (index >= from) {
                    delivered++;
                    return new SourceFrame(index, index / fps, null, width(), height(), oneLine(e));
                }
                continue;
            }
            if (f == null) {
                checkComplete(index);
                return null;
            }
            consecutiveErrors = 0;
            if (f.imageWidth != width() || f.imageHeight != height()) {
                throw new InputException(input + ": frame " + index + " is " + f.imageWidth + "x" + f.imageHeight
                        + " px, the stream's frames are " + width() + "x" + height());
            }
            if (index < from) {
                continue;
            }
            delivered++;
            return new SourceFrame(index, index / fps, crop(f), width(), height(), null);
        }
        return null;
    }

    /**
     * Rejects a stream that ends more than two frames short of the length its stream header
     * announces: a truncated file, or damage FFmpeg skipped over, after which frame indices and
     * timestamps could not be trusted. When the container has no frame count (e.g. Matroska) and
     * FFmpeg estimated it from the duration, only a stream 10% short is rejected.
     */
    private void checkComplete(int decoded) {
        if (expected > 0 && (exact ? decoded < expected - 2 : decoded < 0.9 * expected)) {
            throw new InputException(input + ": truncated or corrupt video: stream ends after " + decoded
                    + " of the " + expected + " frames the container announces");
        }
        if (delivered == 0) {
            throw new InputException(input + ": no frames" + (from > 0 ? " at or after frame " + from : ""));
        }
    }

    /**
     * The ROI's luma as a gray image: copied as is, or, for limited-range luma, mapped through
     * {@link #lut} by OpenCV's {@code LUT} straight from the decoder's buffer (vectorised, unlike a
     * Java loop over the pixels).
     */
    private GrayImage crop(Frame f) {
        ByteBuffer buf = (ByteBuffer) f.image[0];
        int stride = f.imageStride;
        byte[] p = new byte[roi.w() * roi.h()];
        if (lut == null) {
            for (int y = 0; y < roi.h(); y++) {
                buf.get((roi.y() + y) * stride + roi.x(), p, y * roi.w(), roi.w());
            }
            return GrayImage.wrap(roi.w(), roi.h(), p);
        }
        try (BytePointer data = new BytePointer(buf);
                Mat whole = new Mat(f.imageHeight, f.imageWidth, opencv_core.CV_8UC1, data, stride);
                Rect r = new Rect(roi.x(), roi.y(), roi.w(), roi.h()); Mat view = new Mat(whole, r);
                Mat mapped = new Mat(roi.h(), roi.w(), opencv_core.CV_8UC1)) {
            opencv_core.LUT(view, lut, mapped);
            mapped.data().get(p);
        }
        return GrayImage.wrap(roi.w(), roi.h(), p);
    }

    @Override
    public void close() {
        closeQuietly();
    }

    private void closeQuietly() {
        close(grabber);
        if (lut != null) {
            lut.close();
        }
    }

    /** FFmpeg's own text for the error code in a grabber message, else the message's first line. */
    static String ffmpegReason(Throwable e) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("error (-?\\d+)").matcher(oneLine(e));
        if (m.find()) {
            byte[] buf = new byte[256];
            if (avutil.av_strerror(Integer.parseInt(m.group(1)), buf, buf.length) == 0) {
                int n = 0;
                while (n < buf.length && buf[n] != 0) {
                    n++;
                }
                return new String(buf, 0, n, java.nio.charset.StandardCharsets.UTF_8);
            }
        }
        return oneLine(e);
    }

    static String oneLine(Throwable e) {
        String m = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        int nl = m.indexOf('\n');
        return nl < 0 ? m : m.substring(0, nl);
    }
}
