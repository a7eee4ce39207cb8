package org.wormsim.base;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;

/**
 * The completeness marker {@value #FILE} of a finished frames folder ({@code render --frames-dir}):
 * how many frames the folder holds, at what rate and size, and which program wrote it. It is written
 * last, inside the folder's transaction ({@link OutputFolder}), so a folder holding it was finished;
 * a reader that finds fewer or more images than it says knows the folder was changed since.
 *
 * @param frames images in the folder
 * @param fps frames per second of the clip
 * @param width image width, px
 * @param height image height, px
 * @param writer the program and version that wrote the folder
 */
public record FramesManifest(int frames, double fps, int width, int height, String writer) {
    /** The marker's file name inside the frames folder. */
    public static final String FILE = "frames.json";

    /** Writes the marker into {@code dir}. */
    public void writeInto(Path dir) throws IOException {
        AtomicFile.writeJson(dir.resolve(FILE), this);
    }

    /**
     * The marker in {@code dir}, or empty when it has none (a folder of images from elsewhere).
     *
     * @throws InputException when the marker is there but cannot be read
     */
    public static Optional<FramesManifest> in(Path dir) {
        Path f = dir.resolve(FILE);
        if (!Files.isRegularFile(f)) {
            return Optional.empty();
        }
        try {
            return Optional.of(Json.mapper().readValue(f.toFile(), FramesManifest.class));
        } catch (IOException e) {
            throw new InputException(f + ": not a frames marker of wormsim render (" + IoProblem.reason(e) + ")");
        }
    }
}
