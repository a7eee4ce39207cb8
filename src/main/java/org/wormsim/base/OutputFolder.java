package org.wormsim.base;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * An output folder written as a transaction: the writer fills a hidden folder
 * {@code .NAME.partial-PID} beside the target, and {@link #commit()} swaps it in whole (the old
 * folder, if any, is renamed aside and then deleted), so the target is either the old complete folder
 * or the new complete one, never a mix. A second writer is kept out by an {@link OutputLock}; what a
 * killed writer left behind is removed by the next one.
 */
public final class OutputFolder implements AutoCloseable {
    /** Names of the hidden folders a writer stages in, or sets aside while swapping. */
    private static final Pattern HIDDEN = Pattern.compile("^\\..+\\.(partial|old)-\\d+$");
    private final String option;
    private final Path target;
    private final Path staging;
    private final OutputLock lock;
    private boolean committed;

    private OutputFolder(String option, Path target, Path staging, OutputLock lock) {
        this.option = option;
        this.target = target;
        this.staging = staging;
        this.lock = lock;
    }

    /**
     * Starts writing {@code target}.
     *
     * @param option how the user named it, for messages (e.g. {@code --out})
     * @param force  whether a non-empty target may be replaced (on commit)
     * @param marker the file every folder of this kind holds ({@code run.json}): {@code force}
     *               replaces only a folder that holds it, never a folder of other files (a home folder
     *               named by mistake)
     * @throws InputException when the target is a file, is not empty and not force (or not of this
     *                        kind), is being written by another process, or cannot be written
     */
    public static OutputFolder begin(String option, Path target, boolean force, String marker) {
        Path t = resolve(option, target);
        checkReplaceable(option, target, t, force, marker);
        OutputLock lock = OutputLock.acquire(option, t);
        try {
            checkReplaceable(option, target, t, force, marker);
            removeLeftovers(t);
            Path staging = t.resolveSibling("." + t.getFileName() + ".partial-" + ProcessHandle.current().pid());
            AtomicFile.deleteTree(staging);
            Files.createDirectories(staging);
            return new OutputFolder(option, t, staging, lock);
        } catch (IOException e) {
            lock.close();
            throw new InputException(option + " " + target + ": cannot write there: " + IoProblem.reason(e));
        } catch (RuntimeException e) {
            lock.close();
            throw e;
        }
    }

    /**
     * Whether {@code dir} is named as a folder a writer is still filling (or died filling), or one
     * set aside while swapping: not a finished output.
     */
    public static boolean isUnfinished(Path dir) {
        Path name = dir.toAbsolutePath().normalize().getFileName();
        return name != null && HIDDEN.matcher(name.toString()).matches();
    }

    /** The hidden folder to write into until {@link #commit()}. */
    public Path dir() {
        return staging;
    }

    /** The folder the output becomes on {@link #commit()}. */
    public Path target() {
        return target;
    }

    /** Swaps the written folder in for the target. */
    public void commit() throws IOException {
        if (committed) {
            return;
        }
        Path old = target.resolveSibling("." + target.getFileName() + ".old-" + ProcessHandle.current().pid());
        boolean hadOld = Files.exists(target);
        if (hadOld) {
            AtomicFile.deleteTree(old);
            move(target, old);
        }
        try {
            move(staging, target);
        } catch (IOException e) {
            if (hadOld) {
                move(old, target);
            }
            throw e;
        }
        committed = true;
        if (hadOld) {
            AtomicFile.deleteTree(old);
        }
    }

    /** Drops the written folder unless committed, and releases the lock. */
    @Override
    public void close() {
        try {
            if (!committed) {
                AtomicFile.deleteTree(staging);
            }
        } catch (IOException ignored) {
            // the next writer of this target removes it (removeLeftovers)
        } finally {
            lock.close();
        }
    }

    @Override
    public String toString() {
        return option + " " + target;
    }

    private static Path resolve(String option, Path target) {
        Path t = target.toAbsolutePath().normalize();
        try {
            if (Files.isSymbolicLink(t)) {
                t = t.toRealPath();
            }
        } catch (IOException e) {
            throw new InputException(option + " " + target + ": " + IoProblem.reason(e));
        }
        if (t.getParent() == null) {
            throw new InputException(option + " " + target + ": cannot replace a file system root");
        }
        return t;
    }

    private static void checkReplaceable(String option, Path given, Path t, boolean force, String marker) {
        if (Files.exists(t) && !Files.isDirectory(t)) {
            throw new InputException(option + " " + given + ": exists and is not a folder");
        }
        if (!Files.isDirectory(t)) {
            return;
        }
        boolean empty;
        try (Stream<Path> s = Files.list(t)) {
            empty = s.findAny().isEmpty();
        } catch (IOException e) {
            throw new InputException(option + " " + given + ": cannot list: " + IoProblem.reason(e));
        }
        if (!empty && !force) {
            throw new InputException(option + " " + given + ": folder is not empty (use --force to replace it)");
        }
        if (!empty && !Files.exists(t.resolve(marker))) {
            throw new InputException(option + " " + given + ": --force replaces only a folder this command wrote"
                    + " before (it holds " + marker + "); this one holds other files: name a new folder");
        }
    }

    /**
     * Hidden folders of writers of this target that died (the caller holds the lock): unfinished ones
     * are deleted; an old folder renamed aside by a writer that died before swapping in its new one
     * is put back.
     */
    private static void removeLeftovers(Path t) throws IOException {
        String name = t.getFileName().toString();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(t.getParent(),
                p -> p.getFileName().toString().startsWith("." + name + ".partial-")
                        || p.getFileName().toString().startsWith("." + name + ".old-"))) {
            for (Path p : ds) {
                if (p.getFileName().toString().startsWith("." + name + ".old-") && !Files.exists(t)) {
                    move(p, t);
                } else {
                    AtomicFile.deleteTree(p);
                }
            }
        }
    }

    private static void move(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(from, to);
        }
    }
}
