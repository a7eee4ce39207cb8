package org.wormsim.video;

import org.bytedeco.ffmpeg.global.avformat;
import org.bytedeco.ffmpeg.global.swscale;
import org.bytedeco.javacpp.Loader;
import org.bytedeco.javacv.FFmpegFrameGrabber;
import org.bytedeco.opencv.global.opencv_imgproc;

/**
 * Loads the native libraries of video decoding and the image stages (FFmpeg, OpenCV and the BLAS
 * it links) on a thread of their own, so that a process which is about to read video does not wait
 * for them after reading its settings: loading takes about 0.6 s, as long as the settings' first
 * reading, and the two then overlap on two cores. JavaCPP's {@code Loader.load} is synchronised, so
 * a stage that needs a library first simply waits for its load to finish.
 */
public final class NativeLibraries {
    private NativeLibraries() {
    }

    /** Starts loading them on a daemon thread and returns at once; a library that fails to load fails again, with its message, where it is used. */
    public static void loadInBackground() {
        Thread t = new Thread(() -> {
            try {
                FFmpegFrameGrabber.tryLoad();
                Loader.load(avformat.class);
                Loader.load(swscale.class);
                Loader.load(opencv_imgproc.class);
            } catch (Throwable e) {
                // reported by the stage that needs the library
            }
        }, "native libraries");
        t.setDaemon(true);
        t.start();
    }
}
