package org.wormsim.video;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.stream.Stream;
import org.bytedeco.opencv.global.opencv_imgcodecs;
import org.bytedeco.opencv.opencv_core.Mat;
import org.wormsim.base.Box;
import org.wormsim.base.FramesManifest;
import org.wormsim.base.GrayImage;
import org.wormsim.base.InputException;
import org.wormsim.base.OutputFolder;

/**
 * Frames from a folder of PNG, JPEG or TIFF images in natural order ({@code 2.png} before
 * {@code 10.png}), read as 8-bit gray by OpenCV's {@code imread}. Images may differ in size; the
 * ROI is clipped to each image (without an ROI each image is used whole) and a frame whose image
 * cannot be read is reported as such. Each image's size is checked against {@link FrameLimits} from
 * its header before it is decoded. A frames folder of {@code wormsim render} holds a
 * {@link FramesManifest}: a folder whose image count differs from it is refused, as is one named
 * as a folder still being written ({@link OutputFolder#isUnfinished}); its frame rate is the
 * folder's own when none is given.
 */
final class ImageFolderSource implements FrameSource {
    private final Path folder;
    private final List<Path> files;
    private final Box roi;
    private final boolean fullFrame;
    private final double fps;
    /** The frame rate the folder's {@link FramesManifest} records, or NaN. */
    private final double markerFps;
    private final int to;
    private final int width;
    private final int height;
    private int nextIndex;

    ImageFolderSource(Path folder, Box roi, double fps, int from, int to) {
        this.folder = folder;
        if (OutputFolder.isUnfinished(folder)) {
            throw new InputException(folder + ": an unfinished output folder (still being written, or its writer"
                    + " was killed); analyze the finished folder");
        }
        try (Stream<Path> s = Files.list(folder)) {
            files = s.filter(p -> Files.isRegularFile(p) && isImage(p)).sorted(Comparator.comparing(
                    p -> p.getFileName().toString(), ImageFolderSource::naturalCompare)).toList();
        } catch (IOException e) {
            throw new InputException(folder + ": cannot list folder: " + e.getMessage());
        }
        if (files.isEmpty()) {
            throw new InputException(folder + ": folder holds no PNG, JPEG or TIFF images" + videoHint(folder));
        }
        Optional<FramesManifest> marker = FramesManifest.in(folder);
        if (marker.isPresent() && marker.get().frames() != files.size()) {
            throw new InputException(folder.resolve(FramesManifest.FILE) + ": says " + marker.get().frames()
                    + " frames, the folder holds " + files.size() + " images (an incomplete or changed frames folder)");
        }
        this.markerFps = marker.map(FramesManifest::fps).orElse(Double.NaN);
        double rate = Double.isNaN(fps) ? markerFps : fps;
        if (!(rate > 0) || !Double.isFinite(rate)) {
            throw new InputException(folder + ": an image folder has no frame rate; pass --fps");
        }
        if (from >= files.size()) {
            throw new InputException(folder + ": no frames at or after frame " + from + " (" + files.size() + " images)");
        }
        FrameLimits.checkImage(files.get(from));
        GrayImage first = read(files.get(from));
        if (first == null) {
            throw new InputException(files.get(from) + ": not an image OpenCV can read");
        }
        width = first.width();
        height = first.height();
        FrameLimits.check(files.get(from).toString(), width, height);
        this.roi = FrameSource.checkRoi(folder, roi, width, height);
        this.fullFrame = roi == null;
        this.fps = rate;
        this.to = to < 0 ? files.size() - 1 : Math.min(to, files.size() - 1);
        this.nextIndex = from;
    }

    /** A hint when the folder holds videos instead: they are inputs themselves. */
    private static String videoHint(Path folder) {
        try (Stream<Path> s = Files.list(folder)) {
            boolean videos = s.map(p -> p.getFileName().toString().toLowerCase(Locale.ROOT))
                    .anyMatch(n -> n.matches(".*\\.(avi|mp4|mkv|mov|mpg|mpeg|wmv|m4v|webm)$"));
            return videos ? " (it holds videos: pass them as inputs, e.g. " + folder.resolve("*.avi") + ")" : "";
        } catch (IOException e) {
            return "";
        }
    }

    private static boolean isImage(Path p) {
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        return !n.startsWith(".") && (n.endsWith(".png") || n.endsWith(".jpg") || n.endsWith(".jpeg")
                || n.endsWith(".tif") || n.endsWith(".tiff"));
    }

    /** Compares names with runs of digits taken as numbers. */
    static int naturalCompare(String a, String b) {
        int i = 0;
        int j = 0;
        while (i < a.length() && j < b.length()) {
            char ca = a.charAt(i);
            char cb = b.charAt(j);
            if (Character.isDigit(ca) && Character.isDigit(cb)) {
                int si = i;
                int sj = j;
                while (i < a.length() && Character.isDigit(a.charAt(i))) {
                    i++;
                }
                while (j < b.length() && Character.isDigit(b.charAt(j))) {
                    j++;
                }
                String na = a.substring(si, i).replaceFirst("^0+(?=.)", "");
                String nb = b.substring(sj, j).replaceFirst("^0+(?=.)", "");
                int c = na.length() != nb.length() ? Integer.compare(na.length(), nb.length()) : na.compareTo(nb);
                if (c != 0) {
                    return c;
                }
            } else {
                if (ca != cb) {
                    return Character.compare(ca, cb);
                }
                i++;
                j++;
            }
        }
        return Integer.compare(a.length() - i, b.length() - j);
    }

    private static GrayImage read(Path file) {
        Mat m;
        try {
            m = opencv_imgcodecs.imread(file.toString(), opencv_imgcodecs.IMREAD_GRAYSCALE);
        } catch (RuntimeException e) {
            return null; // OpenCV refuses the file (a size beyond its own limits, a damaged header)
        }
        try {
            if (m == null || m.empty()) {
                return null;
            }
            return MatImages.gray(m);
        } finally {
            if (m != null) {
                m.close();
            }
        }
    }

    @Override
    public int width() {
        return width;
    }

    @Override
    public int height() {
        return height;
    }

    @Override
    public Box roi() {
        return roi;
    }

    @Override
    public double nativeFps() {
        return markerFps;
    }

    @Override
    public int expectedFrames() {
        return files.size();
    }

    @Override
    public SourceFrame next() {
        if (nextIndex > to) {
            return null;
        }
        int index = nextIndex++;
        double t = index / fps;
        FrameLimits.checkImage(files.get(index));
        GrayImage img = read(files.get(index));
        if (img == null) {
            return new SourceFrame(index, t, null, 0, 0, files.get(index).getFileName() + ": unreadable image");
        }
        if (fullFrame) {
            return new SourceFrame(index, t, img, img.width(), img.height(), null);
        }
        int x1 = Math.min(roi.right(), img.width());
        int y1 = Math.min(roi.bottom(), img.height());
        if (x1 <= roi.x() || y1 <= roi.y()) {
            return new SourceFrame(index, t, null, img.width(), img.height(),
                    files.get(index).getFileName() + ": image smaller than the ROI");
        }
        Box b = new Box(roi.x(), roi.y(), x1 - roi.x(), y1 - roi.y());
        GrayImage out = b.x() == 0 && b.y() == 0 && b.w() == img.width() && b.h() == img.height() ? img : img.crop(b);
        return new SourceFrame(index, t, out, img.width(), img.height(), null);
    }

    @Override
    public void close() {
        // nothing held open between frames
    }

    @Override
    public String toString() {
        return folder.toString();
    }
}
