package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.IoProblem;
import org.wormsim.base.Json;

/**
 * What is known of each item of a batch folder, from files only: {@code batch/status/ID.json}
 * (done or failed, written atomically when the item ends) and {@code batch/running/ID} (written
 * when it starts, removed when it ends). A running mark without a status and without a live task
 * is an item killed midway. A status file that cannot be read (truncated, garbage, another item's)
 * is {@link State#CORRUPT}: the item is not done, {@code jobs} names the file and {@code --resume}
 * redoes it.
 */
public final class Ledger {
    /** How an item ended. */
    public enum State {
        DONE, FAILED,
        /** Read only, never written: the status file is unreadable, so how the item ended is unknown. */
        CORRUPT
    }

    /** The record of an ended item. */
    public record Status(String id, State state, int exitCode, String message, double seconds) {
    }

    private final Path dir;

    public Ledger(Path batchDir) {
        this.dir = batchDir.resolve(BatchPlan.FOLDER);
    }

    /** The item's status: empty when it has none, {@link State#CORRUPT} (naming the file) when it cannot be read. */
    public Optional<Status> status(String id) {
        Path f = statusFile(id);
        if (!Files.exists(f)) {
            return Optional.empty();
        }
        try {
            Status s = Json.mapper().readValue(f.toFile(), Status.class);
            if (s == null || !id.equals(s.id()) || s.state() == null || s.state() == State.CORRUPT) {
                return Optional.of(corrupt(id, f, "not a status of " + id));
            }
            return Optional.of(s);
        } catch (IOException e) {
            return Optional.of(corrupt(id, f, IoProblem.reason(e)));
        }
    }

    private static Status corrupt(String id, Path f, String why) {
        return new Status(id, State.CORRUPT, -1, "corrupt status file " + f + " (" + why + "); --resume redoes it", 0);
    }

    public boolean done(String id) {
        return status(id).map(s -> s.state() == State.DONE).orElse(false);
    }

    /** Whether the item was started and has not ended (running now, or killed). */
    public boolean started(String id) {
        return Files.exists(runningFile(id));
    }

    /** The start mark's text (task and host), or empty. */
    public String startNote(String id) {
        try {
            return Files.isRegularFile(runningFile(id)) ? Files.readString(runningFile(id)).strip() : "";
        } catch (IOException e) {
            return "";
        }
    }

    void markStarted(String id, String note) throws IOException {
        Files.deleteIfExists(statusFile(id));
        AtomicFile.writeString(runningFile(id), note + "\n");
    }

    void record(Status s) throws IOException {
        AtomicFile.writeJson(statusFile(s.id()), s);
        Files.deleteIfExists(runningFile(s.id()));
    }

    /** Forgets an item's status (before it is redone). */
    void clear(String id) throws IOException {
        Files.deleteIfExists(statusFile(id));
        Files.deleteIfExists(runningFile(id));
    }

    Path logFile(String id) {
        return dir.resolve("logs").resolve(id + ".log");
    }

    private Path statusFile(String id) {
        return dir.resolve("status").resolve(id + ".json");
    }

    private Path runningFile(String id) {
        return dir.resolve("running").resolve(id);
    }
}
