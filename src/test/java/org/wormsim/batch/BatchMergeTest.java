package org.wormsim.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BatchMergeTest {
    @TempDir
    Path dir;

    private BatchPlan fits(String... ids) throws Exception {
        List<BatchPlan.PlanItem> items = java.util.Arrays.stream(ids)
                .map(id -> new BatchPlan.PlanItem(id, List.of("fit", "--out", dir.resolve(id).toString()), id)).toList();
        BatchPlan plan = new BatchPlan("fit", "test", items);
        plan.write(dir);
        return plan;
    }

    @Test
    void aStatusFileThatCannotBeReadIsCorruptNamingItAndNotDone() throws Exception {
        fits("a", "b", "c");
        Ledger ledger = new Ledger(dir);
        ledger.record(new Ledger.Status("a", Ledger.State.DONE, 0, "", 1));
        ledger.record(new Ledger.Status("b", Ledger.State.DONE, 0, "", 1));
        Files.writeString(dir.resolve("batch/status/a.json"), "{\"id\": \"a\", \"sta");
        Files.copy(dir.resolve("batch/status/b.json"), dir.resolve("batch/status/c.json"));
        for (String id : List.of("a", "c")) {
            assertEquals(Ledger.State.CORRUPT, ledger.status(id).orElseThrow().state(), id);
            assertTrue(ledger.status(id).orElseThrow().message().contains(dir.resolve("batch/status/" + id + ".json")
                    .toString()), ledger.status(id).orElseThrow().message());
            assertFalse(ledger.done(id), id);
        }
        Files.createDirectories(dir.resolve("b"));
        List<JobsReport.Line> lines = JobsReport.of(dir).lines();
        assertEquals(List.of(JobsReport.State.CORRUPT, JobsReport.State.DONE, JobsReport.State.CORRUPT),
                lines.stream().map(JobsReport.Line::state).toList());
    }

    @Test
    void aDoneFitWhoseResultCannotBeReadKeepsItsRowIsNamedAndIsRecordedFailed() throws Exception {
        fits("a", "b");
        Ledger ledger = new Ledger(dir);
        for (String id : List.of("a", "b")) {
            ledger.record(new Ledger.Status(id, Ledger.State.DONE, 0, "", 1));
            Files.createDirectories(dir.resolve(id));
        }
        Files.writeString(dir.resolve("a/fit.json"),
                "{\"result\": {\"objective\": 1.5, \"evaluations\": 10, \"parameters\": {\"k\": 2}}}");
        Files.writeString(dir.resolve("b/fit.json"), "{\"result\": {\"obj");

        BatchMerge.Merged m = BatchMerge.write(dir);

        assertFalse(m.complete());
        assertEquals(1, m.leftOut().size(), m.text());
        assertTrue(m.leftOut().get(0).startsWith("b (corrupt: done, but its result cannot be read: "
                + dir.resolve("b/fit.json")), m.text());
        assertEquals(List.of("fit,status,objective,evaluations,k", "a,done,1.5,10,2", "b,corrupt,,,"),
                Files.readAllLines(dir.resolve(FitTable.CSV)));
        assertEquals(Ledger.State.FAILED, ledger.status("b").orElseThrow().state(), "so --resume redoes it");
        assertEquals(List.of(1), BatchFolder.pending(dir, BatchPlan.read(dir), false));
    }

    @Test
    void pathsInsideTheFolderAreStoredRelativeAndReadBackAgainstWhereThePlanIs() throws Exception {
        BatchPlan plan = fits("a");
        String text = Files.readString(BatchPlan.file(dir));
        assertFalse(text.contains(dir.toString()), text);
        assertTrue(plan.sameItems(BatchPlan.read(dir)));
        Path moved = dir.resolveSibling(dir.getFileName() + "-moved");
        Files.move(dir, moved);
        try {
            assertEquals(List.of("fit", "--out", moved.resolve("a").toString()), BatchPlan.read(moved).items().get(0).args());
        } finally {
            Files.move(moved, dir);
        }
    }
}
