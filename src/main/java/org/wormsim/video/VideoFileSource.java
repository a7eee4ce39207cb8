package org.wormsim.video;

import java.nio.ByteBuffer;
import java.nio.file.Path;
import org.bytedeco.ffmpeg.global.avutil;
import org.bytedeco.javacv.FFmpegFrameGrabber;
import org.bytedeco.javacv.Frame;
import org.wormsim.analyzer.Box;
import org.wormsim.analyzer.GrayImage;
import org.wormsim.io.InputException;

/**
 * Frames of a video file decoded by FFmpeg (JavaCV's {@link FFmpegFrameGrabber}), converted to
 * 8-bit gray by FFmpeg itself and cropped to the ROI. A frame that fails to decode is reported as
 * such; after {@value #MAX_CONSECUTIVE_ERRORS} failures in a row, or when the stream ends well
 * before the frame count the container announces, the whole input is rejected as corrupt.
 */
final class VideoFileSource implements FrameSource {
    static final int MAX_CONSECUTIVE_ERRORS = 10;
    private final Path input;
    private final FFmpegFrameGrabber grabber;
    private final Box roi;
    private final double fps;
    private final int from;
    private final int to;
    private final int expected;
    private int nextIndex;
    private int consecutiveErrors;
    private int delivered;

    VideoFileSource(Path input, Box roi, double fps, int from, int to) {
        this.input = input;
        avutil.av_log_set_level(avutil.AV_LOG_QUIET);
        grabber = new FFmpegFrameGrabber(input.toFile());
        grabber.setPixelFormat(avutil.AV_PIX_FMT_GRAY8);
        try {
            grabber.start();
        } catch (Exception | LinkageError e) {
            closeQuietly();
            throw new InputException(input + ": not a video FFmpeg can read (" + ffmpegReason(e) + ")");
        }
        if (!grabber.hasVideo() || grabber.getImageWidth() <= 0 || grabber.getImageHeight() <= 0) {
            closeQuietly();
            throw new InputException(input + ": holds no video stream");
        }
        try {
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
        this.expected = announcedFrames();
    }

    /** The stream header's frame count (AVI/MP4 store it; it survives truncation), else FFmpeg's estimate. */
    private int announcedFrames() {
        int vs = grabber.getVideoStream();
        org.bytedeco.ffmpeg.avformat.AVFormatContext fc = grabber.getFormatContext();
        if (fc != null && vs >= 0 && vs < fc.nb_streams()) {
            long n = fc.streams(vs).nb_frames();
            if (n > 0 && n < Integer.MAX_VALUE) {
                return (int) n;
            }
        }
        return grabber.getLengthInVideoFrames();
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
            if (index < from) {
                continue;
            }
            delivered++;
            return new SourceFrame(index, index / fps, crop(f), width(), height(), null);
        }
        return null;
    }

    /** Rejects a stream that ended long before the container's announced length (truncated file). */
    private void checkComplete(int decoded) {
        if (expected > 0 && decoded < expected * 0.95 && decoded < expected - 2) {
            throw new InputException(input + ": truncated or corrupt video: stream ends after " + decoded
                    + " of the " + expected + " frames the container announces");
        }
        if (delivered == 0) {
            throw new InputException(input + ": no frames" + (from > 0 ? " at or after frame " + from : ""));
        }
    }

    private GrayImage crop(Frame f) {
        ByteBuffer buf = (ByteBuffer) f.image[0];
        int stride = f.imageStride;
        byte[] p = new byte[roi.w() * roi.h()];
        for (int y = 0; y < roi.h(); y++) {
            buf.get((roi.y() + y) * stride + roi.x(), p, y * roi.w(), roi.w());
        }
        return GrayImage.wrap(roi.w(), roi.h(), p);
    }

    @Override
    public void close() {
        closeQuietly();
    }

    private void closeQuietly() {
        try {
            grabber.close();
        } catch (Exception e) {
            // nothing useful to do: the grabber is released either way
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
