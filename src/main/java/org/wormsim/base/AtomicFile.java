package org.wormsim.base;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * Writes a file under a temporary name beside its target and renames it into place only when the
 * writer finished, so a reader never sees a half-written file that looks complete; and deletes
 * what such writes leave behind.
 */
public final class AtomicFile {
    /** Body of a write; may throw I/O errors. */
    @FunctionalInterface
    public interface Writer {
        void write(OutputStream out) throws IOException;
    }

    private AtomicFile() {
    }

    /**
     * Writes {@code target} through {@code body}; an I/O error names the target (a full disk says
     * which file it was writing).
     */
    public static void write(Path target, Writer body) throws IOException {
        try {
            writeOrFail(target, body);
        } catch (java.nio.file.FileSystemException e) {
            throw e;
        } catch (IOException e) {
            Throwable root = e;
            while (root.getCause() instanceof IOException inner) {
                root = inner;
            }
            java.nio.file.FileSystemException named = new java.nio.file.FileSystemException(target.toString(), null,
                    IoProblem.reason(root));
            named.initCause(e);
            throw named;
        }
    }

    private static void writeOrFail(Path target, Writer body) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, "." + target.getFileName() + ".", ".part");
        try {
            readableByAll(tmp);
            try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                body.write(out);
            }
            try {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    /** Temp files are created owner-only; the finished file gets the usual rw-r--r--. */
    private static void readableByAll(Path p) throws IOException {
        if (p.getFileSystem().supportedFileAttributeViews().contains("posix")) {
            Files.setPosixFilePermissions(p, java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--"));
        }
    }

    /** Writes {@code value} as indented JSON with the strict mapper. */
    public static void writeJson(Path target, Object value) throws IOException {
        byte[] bytes = Json.mapper().writeValueAsBytes(value);
        write(target, out -> {
            out.write(bytes);
            out.write('\n');
        });
    }

    /** Deletes {@code p}, a file or a folder with all it holds; nothing when it does not exist. */
    public static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p)) {
            return;
        }
        try (Stream<Path> w = Files.walk(p)) {
            for (Path q : w.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(q);
            }
        }
    }

    public static void writeString(Path target, String text) throws IOException {
        write(target, out -> out.write(text.getBytes(java.nio.charset.StandardCharsets.UTF_8)));
    }
}
