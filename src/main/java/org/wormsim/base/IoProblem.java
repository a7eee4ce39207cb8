package org.wormsim.base;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.CharacterCodingException;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.util.Optional;

/**
 * What a failed file operation means to the user: an I/O error the user's setup caused (permission
 * denied, no such file, a file where a folder is meant, a full or read-only disk) as one line naming
 * the file, rather than a trace. Errors this cannot name stay bugs.
 */
public final class IoProblem {
    private IoProblem() {
    }

    /**
     * Refuses an input that exists but is neither a regular file nor a folder (a named pipe, a socket,
     * a device), whose reading could block for ever.
     */
    public static void requireFileOrFolder(java.nio.file.Path input) {
        if (java.nio.file.Files.exists(input) && !java.nio.file.Files.isRegularFile(input)
                && !java.nio.file.Files.isDirectory(input)) {
            throw new InputException(input + ": not a regular file or folder (a pipe, socket or device)");
        }
    }

    /** Why {@code e} failed, in a few words ("permission denied", "no space left on device", …). */
    public static String reason(Throwable e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof NoSuchFileException) {
            return "no such file or folder";
        }
        if (e instanceof NotDirectoryException) {
            return "not a folder";
        }
        if (e instanceof FileAlreadyExistsException) {
            return "already exists";
        }
        if (e instanceof DirectoryNotEmptyException) {
            return "folder is not empty";
        }
        if (e instanceof CharacterCodingException) {
            return "not a UTF-8 text file";
        }
        if (e instanceof FileSystemException fs && fs.getReason() != null) {
            return fs.getReason().toLowerCase(java.util.Locale.ROOT);
        }
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m.lines().findFirst().orElse(m);
    }

    /**
     * The user error hidden in {@code e}'s causes: a file-system refusal naming its file, or a full
     * disk; empty when {@code e} is a bug.
     */
    public static Optional<InputException> asUserError(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof UncheckedIOException u) {
                t = u.getCause();
            }
            if (t instanceof FileSystemException fs && fs.getFile() != null) {
                Optional<java.nio.file.Path> inTheWay = fileInTheWay(java.nio.file.Path.of(fs.getFile()),
                        fs instanceof FileAlreadyExistsException);
                if (inTheWay.isPresent()) {
                    return Optional.of(new InputException(inTheWay.get() + ": is a file, where a folder is meant", e));
                }
                String other = fs.getOtherFile() == null ? "" : " (" + asTarget(fs.getOtherFile()) + ")";
                return Optional.of(new InputException(asTarget(fs.getFile()) + other + ": " + reason(fs), e));
            }
            if (t instanceof IOException io && userCaused(io)) {
                return Optional.of(new InputException("cannot write: " + reason(io), e));
            }
        }
        return Optional.empty();
    }

    /** A path inside an output being written ({@code .NAME.partial-PID/…}) as the user named it ({@code NAME/…}). */
    private static String asTarget(String path) {
        return path.replaceAll("(^|/)\\.([^/]+)\\.partial-\\d+(?=/|$)", "$1$2");
    }

    /** The regular file among {@code p}'s parents (or {@code p} itself, when a folder was to be made there). */
    private static Optional<java.nio.file.Path> fileInTheWay(java.nio.file.Path p, boolean itself) {
        for (java.nio.file.Path q = itself ? p : p.getParent(); q != null; q = q.getParent()) {
            if (java.nio.file.Files.isRegularFile(q)) {
                return Optional.of(q);
            }
        }
        return Optional.empty();
    }

    private static boolean userCaused(IOException e) {
        String m = String.valueOf(e.getMessage()).toLowerCase(java.util.Locale.ROOT);
        return m.contains("no space left") || m.contains("disk quota") || m.contains("read-only file system")
                || m.contains("permission denied") || m.contains("file too large");
    }
}
