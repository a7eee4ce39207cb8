package org.wormsim.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.InputException;
import org.wormsim.sim.ProgressListener;

class BatchRunnerTest {
    /** An item that writes one file, or fails as told. */
    private record FileItem(Path file, String failure) implements BatchItem {
        @Override
        public String id() {
            return file.getFileName().toString();
        }

        @Override
        public boolean upToDate() {
            return Files.exists(file);
        }

        @Override
        public String run() throws IOException {
            if (failure != null) {
                throw new InputException(id() + ": " + failure);
            }
            Files.writeString(file, "done");
            return id() + ": written";
        }
    }

    @Test
    void oneBadItemFailsAloneTheOthersRunAndTheSummarySaysWhichFailed(@TempDir Path dir) {
        for (int threads : new int[] {1, 3}) {
            Path d = dir.resolve("t" + threads);
            List<BatchItem> items = new ArrayList<>();
            for (int i = 0; i < 5; i++) {
                items.add(new FileItem(d.resolve("item" + i), i == 2 ? "corrupt input" : null));
            }
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            d.toFile().mkdirs();
            BatchSummary s = new BatchRunner(new PrintWriter(out), new PrintWriter(err), ProgressListener.NONE)
                    .run(items, BatchRunner.Mode.SKIP_DONE, threads);
            assertEquals(1, s.exitCode());
            assertEquals(List.of(new BatchSummary.Failure("item2", "item2: corrupt input")), s.failures());
            for (int i : new int[] {0, 1, 3, 4}) {
                assertTrue(Files.exists(d.resolve("item" + i)), "item" + i + " ran");
            }
            assertEquals("wormsim: item2: corrupt input", err.toString().strip());
            StringWriter summary = new StringWriter();
            s.print(new PrintWriter(summary), "items");
            assertTrue(summary.toString().startsWith("4 of 5 items done, 1 failed:\n  FAILED item2: corrupt input"),
                    summary.toString());
        }
    }

    @Test
    void itemsUpToDateAreSkippedUnlessForced(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("a");
        Files.writeString(f, "old");
        List<BatchItem> items = List.of(new FileItem(f, null));
        PrintWriter sink = new PrintWriter(new StringWriter());
        BatchSummary skipped = new BatchRunner(sink, sink, ProgressListener.NONE).run(items, BatchRunner.Mode.SKIP_DONE, 1);
        assertEquals(1, skipped.skipped());
        assertEquals("old", Files.readString(f));
        BatchSummary forced = new BatchRunner(sink, sink, ProgressListener.NONE).run(items, BatchRunner.Mode.FORCE, 1);
        assertEquals(0, forced.skipped());
        assertEquals("done", Files.readString(f));
    }
}
