package org.wormsim.base;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Who may take an output's lock ({@link OutputLock}): a live holder keeps it, a lock no writer holds is taken over. */
class OutputLockTest {
    @TempDir
    Path dir;

    /** This process's token, as a lock it holds reads. */
    private String ownToken() throws Exception {
        try (OutputLock l = OutputLock.acquire("--out", dir.resolve("probe"))) {
            return Files.readString(l.file()).strip();
        }
    }

    @Test
    void aLiveHoldersLockIsKeptAndNamedInTheRefusal() throws Exception {
        String token = ownToken();
        Path lock = dir.resolve(".out.lock");
        Files.writeString(lock, token + "\n");
        InputException e = assertThrows(InputException.class, () -> OutputLock.acquire("--out", dir.resolve("out")));
        assertTrue(e.getMessage().contains("being written by process " + ProcessHandle.current().pid()), e.getMessage());
        assertEquals(token, Files.readString(lock).strip(), "the holder's lock is untouched");
    }

    @Test
    void aLockCutShortByItsWritersDeathIsTakenOver() throws Exception {
        String token = ownToken();
        Path lock = dir.resolve(".out.lock");
        Files.writeString(lock, token.substring(0, token.indexOf(' ') + 5));
        try (OutputLock l = OutputLock.acquire("--out", dir.resolve("out"))) {
            assertEquals(lock, l.file());
            assertEquals(token, Files.readString(lock).strip(), "the lock now names this process");
        }
    }

    @Test
    void aDeadWritersLockAndTheFileItWasLinkedFromAreRemovedWhenTakenOver() throws Exception {
        long dead = new ProcessBuilder("true").start().pid();
        while (ProcessHandle.of(dead).map(ProcessHandle::isAlive).orElse(false)) {
            Thread.sleep(10);
        }
        String token = dead + " 2026-01-01T00:00:00Z " + ownToken().split(" ")[2];
        Files.writeString(dir.resolve(".out.lock"), token + "\n");
        Path own = dir.resolve(".out.lock." + dead + ".tmp");
        Files.writeString(own, token + "\n");
        try (OutputLock l = OutputLock.acquire("--out", dir.resolve("out"))) {
            assertTrue(Files.readString(l.file()).startsWith(ProcessHandle.current().pid() + " "));
        }
        assertTrue(Files.notExists(own), "the dead writer's file is gone");
        try (var left = Files.list(dir)) {
            assertEquals(java.util.List.of(), left.filter(p -> p.getFileName().toString().startsWith(".out")).toList(),
                    "nothing of the lock is left once released");
        }
    }

    @Test
    void aFreshEmptyLockIsOneBeingWrittenAndIsNotTaken() throws Exception {
        Files.createFile(dir.resolve(".out.lock"));
        InputException e = assertThrows(InputException.class, () -> OutputLock.acquire("--out", dir.resolve("out")));
        assertTrue(e.getMessage().contains("being written by a writer that is starting"), e.getMessage());
    }
}
