package org.wormsim.video;

import java.nio.file.Path;
import org.bytedeco.ffmpeg.global.avcodec;
import org.bytedeco.javacv.FFmpegFrameRecorder;

/** Writes odd videos for tests. */
public final class TestVideos {
    private TestVideos() {
    }

    /** The first {@code frames} frames of {@code src} re-encoded into another container and codec. */
    public static Path transcode(Path src, Path dst, String format, int codec, int frames) throws Exception {
        try (org.bytedeco.javacv.FFmpegFrameGrabber g = new org.bytedeco.javacv.FFmpegFrameGrabber(src.toFile())) {
            g.start();
            try (FFmpegFrameRecorder r = new FFmpegFrameRecorder(dst.toFile(), g.getImageWidth(), g.getImageHeight())) {
                r.setFormat(format);
                r.setVideoCodec(codec);
                r.setFrameRate(g.getFrameRate());
                r.start();
                for (int i = 0; i < frames; i++) {
                    r.record(g.grabImage());
                }
                r.stop();
            }
        }
        return dst;
    }

    /** A valid AVI container with a video stream and no frames. */
    public static Path zeroFrames(Path file) throws Exception {
        try (FFmpegFrameRecorder r = new FFmpegFrameRecorder(file.toFile(), 64, 48)) {
            r.setFormat("avi");
            r.setVideoCodec(avcodec.AV_CODEC_ID_MJPEG);
            r.setPixelFormat(org.bytedeco.ffmpeg.global.avutil.AV_PIX_FMT_YUVJ420P);
            r.setFrameRate(10);
            r.start();
            r.stop();
        }
        return file;
    }
}
