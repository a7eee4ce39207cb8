package org.wormsim.video;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Locale;
import org.bytedeco.ffmpeg.global.avcodec;
import org.bytedeco.ffmpeg.global.avutil;
import org.bytedeco.javacv.FFmpegFrameRecorder;
import org.bytedeco.javacv.Frame;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;

/**
 * Writes 8-bit grey frames to a video file through FFmpeg, the codec chosen by the file's
 * extension: {@code .mp4} H.264 (libopenh264, the only H.264 encoder in this FFmpeg build),
 * {@code .avi} MJPEG, {@code .mkv} FFV1 (lossless). The file is written under a temporary name
 * and moved into place on {@link #close()}, so a crash never leaves a clip that looks complete.
 * Muxer and encoder run bit-exact: the same frames give the same bytes in every container.
 */
public final class VideoSink implements AutoCloseable {
    private final Path target;
    private final Path temp;
    private final int width;
    private final int height;
    private final FFmpegFrameRecorder recorder;
    private final Frame frame;
    private boolean closed;

    /**
     * @param width frame width, px (even for .mp4 and .avi)
     * @param height frame height, px (even for .mp4 and .avi)
     * @param fps frame rate, frames/s
     * @throws IOException when the codec is unknown or FFmpeg cannot open the file
     */
    public VideoSink(Path target, int width, int height, double fps) throws IOException {
        this.target = target;
        this.width = width;
        this.height = height;
        String ext = extension(target);
        if (!ext.equals("mp4") && !ext.equals("avi") && !ext.equals("mkv")) {
            throw new IOException(target + ": unsupported video extension '." + ext + "' (use .mp4, .avi or .mkv)");
        }
        if (!ext.equals("mkv")) {
            requireEven(width, height, ext);
        }
        this.temp = writableTemp(target, ext);
        // FFmpeg's own console chatter (stream dumps, encoder notes); failures still surface as exceptions
        avutil.av_log_set_level(avutil.AV_LOG_ERROR);
        recorder = new FFmpegFrameRecorder(temp.toFile(), width, height, 0);
        recorder.setFrameRate(fps);
        // bit-exact muxing and encoding: no random Matroska segment UID, no creation date, no
        // library version strings, so the same frames give the same bytes
        recorder.setOption("fflags", "+bitexact");
        recorder.setVideoOption("flags", "+bitexact");
        switch (ext) {
            case "mp4" -> {
                recorder.setFormat("mp4");
                recorder.setVideoCodec(avcodec.AV_CODEC_ID_H264);
                recorder.setPixelFormat(avutil.AV_PIX_FMT_YUV420P);
                recorder.setVideoBitrate((int) Math.min(40e6, Math.max(2e6, 0.5 * width * height * fps)));
                recorder.setGopSize((int) Math.max(1, Math.round(fps * 2)));
            }
            case "avi" -> {
                recorder.setFormat("avi");
                recorder.setVideoCodec(avcodec.AV_CODEC_ID_MJPEG);
                recorder.setPixelFormat(avutil.AV_PIX_FMT_YUVJ420P);
                recorder.setVideoQuality(2);
            }
            case "mkv" -> {
                recorder.setFormat("matroska");
                recorder.setVideoCodec(avcodec.AV_CODEC_ID_FFV1);
                recorder.setPixelFormat(avutil.AV_PIX_FMT_GRAY8);
            }
            default -> throw new IllegalStateException("extension checked above: " + ext);
        }
        frame = new Frame(width, height, Frame.DEPTH_UBYTE, 1);
        try {
            recorder.start();
        } catch (FFmpegFrameRecorder.Exception e) {
            release();
            Files.deleteIfExists(temp);
            throw new IOException(target + ": cannot start the video encoder: " + e.getMessage(), e);
        }
    }

    /**
     * The hidden temporary file beside {@code target}, created empty to prove the folder can be
     * written before any encoding starts.
     *
     * @throws InputException naming the file when it is a folder, or its folder cannot be made or written
     */
    private static Path writableTemp(Path target, String ext) {
        if (Files.isDirectory(target)) {
            throw new InputException(target + ": is a folder, not a video file");
        }
        Path dir = target.toAbsolutePath().getParent();
        Path temp = dir.resolve("." + target.getFileName() + ".part." + ext);
        try {
            Files.createDirectories(dir);
            Files.newOutputStream(temp).close();
            return temp;
        } catch (IOException e) {
            throw new InputException(target + ": cannot write the video there: " + IoProblem.reason(e));
        }
    }

    /** Appends one frame: {@code grey} holds width × height bytes, rows top to bottom. */
    public void write(byte[] grey) throws IOException {
        if (grey.length != width * height) {
            throw new IllegalArgumentException("frame has " + grey.length + " px, expected " + width * height);
        }
        ByteBuffer buf = (ByteBuffer) frame.image[0];
        int stride = frame.imageStride;
        for (int y = 0; y < height; y++) {
            buf.position(y * stride);
            buf.put(grey, y * width, width);
        }
        buf.rewind();
        try {
            recorder.record(frame, avutil.AV_PIX_FMT_GRAY8);
        } catch (FFmpegFrameRecorder.Exception e) {
            throw new IOException(target + ": encoding failed: " + e.getMessage(), e);
        }
    }

    /**
     * Free space below which a finished video is taken as cut short by a full disk: FFmpeg's file
     * output drops a write that fails for want of space without an error, so a full disk is known
     * only by what is left on it; less than one of FFmpeg's write buffers (32 KiB) twice over.
     */
    static final long FULL_DISK_BYTES = 64 * 1024;

    /** Finishes the file and moves it into place; refuses one a full disk cut short. */
    @Override
    public void close() throws IOException {
        if (closed) {
            return;
        }
        closed = true;
        try {
            recorder.stop();
        } catch (FFmpegFrameRecorder.Exception e) {
            release();
            Files.deleteIfExists(temp);
            throw new IOException(target + ": cannot finish the video: " + e.getMessage(), e);
        }
        release();
        requireNotCutShort(temp, target);
        Files.move(temp, target, StandardCopyOption.REPLACE_EXISTING);
    }

    /**
     * Refuses {@code temp}, just written by FFmpeg for {@code target}, and deletes it, when the disk
     * it is on has less than {@link #FULL_DISK_BYTES} left: the write was likely cut short.
     */
    static void requireNotCutShort(Path temp, Path target) throws IOException {
        long free = Files.getFileStore(temp).getUsableSpace();
        if (free < FULL_DISK_BYTES) {
            AtomicFile.deleteTree(temp);
            throw new java.nio.file.FileSystemException(target.toString(), null, "no space left on device (" + free
                    + " bytes free after the video was written: FFmpeg does not report a write that failed, so the"
                    + " file would be cut short)");
        }
    }

    /** Gives up: frees the encoder and deletes the partial file; nothing appears at the target. */
    public void abort() {
        if (!closed) {
            closed = true;
            release();
        }
        try {
            Files.deleteIfExists(temp);
        } catch (IOException e) {
            // best effort: the partial file has a hidden name
        }
    }

    /**
     * Checks that {@code target}'s extension names a supported container and that a
     * {@code width} × {@code height} frame can be encoded (both even, as the encoders need).
     *
     * @throws InputException naming what is wrong otherwise
     */
    public static void checkSupported(Path target, int width, int height) {
        String ext = extension(target);
        if (!ext.equals("mp4") && !ext.equals("avi") && !ext.equals("mkv")) {
            throw new InputException(target + ": unsupported video extension '." + ext + "' (use .mp4, .avi or .mkv)");
        }
        if (width % 2 != 0 || height % 2 != 0) {
            throw new InputException("--size must be even in both directions for video, got " + width + "x" + height);
        }
    }

    private void release() {
        try {
            recorder.release();
        } catch (FFmpegFrameRecorder.Exception e) {
            // nothing more to free
        }
        frame.close();
    }

    private static String extension(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot < 0 ? "" : n.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    private static void requireEven(int w, int h, String ext) throws IOException {
        if (w % 2 != 0 || h % 2 != 0) {
            throw new IOException("." + ext + " needs an even frame size, got " + w + "x" + h);
        }
    }
}
