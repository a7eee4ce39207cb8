package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.Json;

/**
 * What is known of each item of a batch folder, from files only: {@code batch/status/ID.json}
 * (done or failed, written atomically when the item ends) and {@code batch/running/ID} (written
 * when it starts, removed when it ends). A running mark without a status and without a live task
 * is an item killed midway.
 */
public final class Ledger {
    /** How an item ended. */
    public enum State {
        DONE, FAILED
    }

    /** The record of an ended item. */
    public record Status(String id, State state, int exitCode, String message, double seconds) {
    }

    private final Path dir;

    public Ledger(Path batchDir) {
        this.dir = batchDir.resolve(BatchPlan.FOLDER);
    }

    public Optional<Status> status(String id) {
        Path f = statusFile(id);
        if (!Files.isRegularFile(f)) {
            return Optional.empty();
        }
        try {
            return Optional.of(Json.mapper().readValue(f.toFile(), Status.class));
        } catch (IOException e) {
            return Optional.empty();
        }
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
