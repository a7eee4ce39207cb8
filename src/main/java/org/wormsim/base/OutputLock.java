package org.wormsim.base;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.Optional;

/**
 * Keeps a second writer out of an output: a lock file {@code .NAME.lock} beside the output
 * {@code NAME}, holding the holder's process id, its start time and host. The token is written to
 * a file of this process's own first and then hard-linked to the lock's name ({@link
 * Files#createLink}: atomic, and refused when the name exists), so a lock is never seen empty or
 * half written, even when its writer is killed while taking it; where the file system has no hard
 * links the lock is created with {@code O_CREAT|O_EXCL} ({@link Files#createFile}) and then
 * written, and an empty lock is taken as one being written for 10 s. A lock whose holder has died
 * on this host (a run killed with SIGKILL), or that is not a token (a file left by a writer that
 * died writing it), is stale and taken over; a live holder, or one on another host, is named in the
 * one-line refusal.
 */
public final class OutputLock implements AutoCloseable {
    /** What {@link #read} gives for a lock it cannot read. */
    private static final String UNREADABLE = "unreadable";
    private final Path file;
    private final String token;
    private boolean held = true;

    private OutputLock(Path file, String token) {
        this.file = file;
        this.token = token;
    }

    /**
     * Locks {@code output} (a file or folder that need not exist yet) for this process.
     *
     * @param option how the user named the output, for messages (e.g. {@code --out})
     * @throws InputException when another live writer holds it, or the lock cannot be written
     */
    public static OutputLock acquire(String option, Path output) {
        Path target = output.toAbsolutePath().normalize();
        Path parent = target.getParent();
        if (parent == null) {
            throw new InputException(option + " " + output + ": cannot write a whole file system root");
        }
        Path file = parent.resolve("." + target.getFileName() + ".lock");
        String token = holderToken();
        for (int attempt = 0; attempt < 3; attempt++) {
            try {
                Files.createDirectories(parent);
                create(file, token);
                return new OutputLock(file, token);
            } catch (FileAlreadyExistsException e) {
                Optional<String> holder = read(file);
                if (holder.isEmpty()) {
                    continue;
                }
                if (!stale(file, holder.get())) {
                    throw new InputException(option + " " + output + ": being written by " + describe(holder.get())
                            + " (lock " + file + "; remove it only if no such run is going on)");
                }
                try {
                    Files.deleteIfExists(file);
                    removeDeadWritersFiles(file);
                } catch (IOException gone) {
                    throw new InputException(option + " " + output + ": cannot remove the stale lock " + file + ": "
                            + IoProblem.reason(gone));
                }
            } catch (IOException e) {
                throw new InputException(option + " " + output + ": cannot write in its folder " + parent
                        + " (its lock and its unfinished output are kept there): " + IoProblem.reason(e));
            }
        }
        throw new InputException(option + " " + output + ": the lock " + file + " keeps changing; another writer is starting");
    }

    /**
     * Creates {@code file} holding {@code token}, whole: a hard link to a file of this process's
     * own, or, where hard links are not supported, created exclusively and then written.
     *
     * @throws FileAlreadyExistsException when {@code file} exists
     */
    private static void create(Path file, String token) throws IOException {
        Path own = file.resolveSibling(file.getFileName() + "." + ProcessHandle.current().pid() + ".tmp");
        Files.writeString(own, token + "\n");
        try {
            Files.createLink(file, own);
        } catch (UnsupportedOperationException | FileSystemException e) {
            if (e instanceof FileAlreadyExistsException exists) {
                throw exists;
            }
            Files.createFile(file);
            Files.writeString(file, token + "\n");
        } finally {
            Files.deleteIfExists(own);
        }
    }

    /** Deletes the files {@link #create} left beside {@code lock} in processes that have died ({@code LOCK.PID.tmp}). */
    private static void removeDeadWritersFiles(Path lock) throws IOException {
        String prefix = lock.getFileName() + ".";
        try (var files = Files.newDirectoryStream(lock.getParent(),
                f -> f.getFileName().toString().startsWith(prefix) && f.getFileName().toString().endsWith(".tmp"))) {
            for (Path f : files) {
                String name = f.getFileName().toString();
                String pid = name.substring(prefix.length(), name.length() - ".tmp".length());
                if (pid.matches("[0-9]{1,18}") && ProcessHandle.of(Long.parseLong(pid)).map(p -> !p.isAlive()).orElse(true)) {
                    Files.deleteIfExists(f);
                }
            }
        }
    }

    /** The lock file, beside the output. */
    public Path file() {
        return file;
    }

    /** Releases the lock if this process still holds it. */
    @Override
    public void close() {
        if (!held) {
            return;
        }
        held = false;
        if (read(file).filter(token::equals).isPresent()) {
            try {
                Files.deleteIfExists(file);
            } catch (IOException ignored) {
                // a lock left behind is stale once this process ends, and is taken over then
            }
        }
    }

    private static Optional<String> read(Path file) {
        try {
            return Optional.of(Files.readString(file, StandardCharsets.UTF_8).strip());
        } catch (NoSuchFileException e) {
            return Optional.empty();
        } catch (IOException e) {
            return Optional.of(UNREADABLE);
        }
    }

    /** {@code pid start host}, where start is the process's start instant (guards against pid reuse). */
    private static String holderToken() {
        ProcessHandle me = ProcessHandle.current();
        return me.pid() + " " + start(me) + " " + host();
    }

    private static boolean stale(Path file, String holder) {
        if (holder.isEmpty()) {
            return olderThanSeconds(file, 10);
        }
        if (UNREADABLE.equals(holder)) {
            return false;
        }
        if (!isToken(holder)) {
            // a writer's token appears whole (create), so a lock that is none was left by a writer
            // that died writing it on a file system without hard links, or is no lock
            return true;
        }
        String[] f = holder.split(" ");
        if (!f[2].equals(host())) {
            return false;
        }
        long pid = Long.parseLong(f[0]);
        Optional<ProcessHandle> p = ProcessHandle.of(pid);
        return p.isEmpty() || !p.get().isAlive() || !start(p.get()).equals(f[1]);
    }

    /** Whether {@code holder} reads as {@code pid start host}. */
    private static boolean isToken(String holder) {
        String[] f = holder.split(" ");
        return f.length == 3 && f[0].matches("[0-9]{1,18}");
    }

    /** An empty lock is one being written; older than this, its writer died between create and write. */
    private static boolean olderThanSeconds(Path file, long seconds) {
        try {
            return Files.getLastModifiedTime(file).toInstant().isBefore(Instant.now().minusSeconds(seconds));
        } catch (IOException e) {
            return true;
        }
    }

    private static String describe(String holder) {
        if (holder.isEmpty()) {
            return "a writer that is starting (its lock is still empty)";
        }
        String[] f = holder.split(" ");
        return f.length == 3 ? "process " + f[0] + " on " + f[2] + " (started " + f[1] + ")"
                : "another process (its lock reads \"" + holder.replaceAll("[^\\x20-\\x7e]", "?").substring(0, Math.min(80, holder.length()))
                        + "\")";
    }

    private static String start(ProcessHandle p) {
        return p.info().startInstant().map(Instant::toString).orElse("unknown");
    }

    private static String host() {
        return Host.NAME;
    }

    /** This machine's name, looked up once. */
    private static final class Host {
        static final String NAME = lookUp();

        private static String lookUp() {
            try {
                return InetAddress.getLocalHost().getHostName().replace(' ', '_');
            } catch (IOException e) {
                return "localhost";
            }
        }
    }
}
