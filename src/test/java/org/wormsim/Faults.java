package org.wormsim;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Real file-system faults for tests: a read-only folder and a small full one, made with tmpfs
 * mounts (root) or, for read-only without root, permissions; and child JVMs to kill. Everything it
 * mounts or starts is undone by {@link #close()}.
 */
public final class Faults implements AutoCloseable {
    private final List<Path> mounts = new ArrayList<>();
    private final List<Process> children = new ArrayList<>();

    /** Whether this process may mount a tmpfs (root with CAP_SYS_ADMIN, as in CI). */
    public static boolean canMount() {
        return Holder.CAN_MOUNT;
    }

    /** A folder at {@code dir} holding copies of {@code files}, on which no one may write, not even root. */
    public Path readOnlyFolder(Path dir, Path... files) throws IOException {
        Files.createDirectories(dir);
        if (canMount()) {
            mount(dir, "size=1m");
        } else {
            TestEnvironment.require(!"root".equals(System.getProperty("user.name")),
                    "a read-only folder: mounting a read-only tmpfs, or a user other than root");
        }
        for (Path f : files) {
            Files.copy(f, dir.resolve(f.getFileName()));
        }
        if (canMount()) {
            run("mount", "-o", "remount,ro", dir.toString());
        } else {
            for (Path f : files) {
                dir.resolve(f.getFileName()).toFile().setWritable(false, false);
            }
            dir.toFile().setWritable(false, false);
        }
        return dir;
    }

    /** A folder at {@code dir} on a file system of {@code kib} KiB, where a write beyond that fails with ENOSPC. */
    public Path smallFileSystem(Path dir, int kib) throws IOException {
        TestEnvironment.require(canMount(), "a full file system: mounting a small tmpfs (root with CAP_SYS_ADMIN)");
        Files.createDirectories(dir);
        mount(dir, "size=" + kib + "k");
        return dir;
    }

    /** Starts {@code wormsim ARGS} in a child JVM with this test's class path, output to {@code log}. */
    public Process wormsim(Path log, String... args) throws IOException {
        return wormsim(List.of(), log, args);
    }

    /** As {@link #wormsim(Path, String...)}, with options for the child JVM (e.g. {@code -Xmx48m}). */
    public Process wormsim(List<String> jvm, Path log, String... args) throws IOException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString()));
        cmd.addAll(jvm);
        cmd.addAll(List.of("-cp", System.getProperty("java.class.path"), "org.wormsim.cli.Main"));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        children.add(p);
        return p;
    }

    /** Sends {@code signal} (e.g. {@code INT}, {@code KILL}) to {@code p}. */
    public static void signal(Process p, String signal) throws IOException, InterruptedException {
        new ProcessBuilder("kill", "-" + signal, Long.toString(p.pid())).inheritIO().start().waitFor();
    }

    private void mount(Path dir, String options) throws IOException {
        run("mount", "-t", "tmpfs", "-o", options, "tmpfs", dir.toString());
        mounts.add(dir);
    }

    @Override
    public void close() throws IOException {
        for (Process p : children) {
            p.destroyForcibly();
            try {
                p.waitFor(20, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        for (Path m : mounts) {
            run("umount", "-l", m.toString());
        }
    }

    private static void run(String... cmd) throws IOException {
        try {
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes());
            if (p.waitFor() != 0) {
                throw new IOException(String.join(" ", cmd) + ": " + out.strip());
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException(e);
        }
    }

    /** Whether a tmpfs can be mounted here, tried once. */
    private static final class Holder {
        static final boolean CAN_MOUNT = probe();

        private static boolean probe() {
            try {
                Path d = Files.createTempDirectory("wormsim-mount-probe");
                try {
                    run("mount", "-t", "tmpfs", "-o", "size=16k", "tmpfs", d.toString());
                    run("umount", d.toString());
                    return true;
                } finally {
                    Files.deleteIfExists(d);
                }
            } catch (IOException e) {
                return false;
            }
        }
    }
}
