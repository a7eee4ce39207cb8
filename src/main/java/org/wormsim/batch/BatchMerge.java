package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Path;

/** The merged outputs of a batch folder, by the command that made it: a sweep's table and plots, fits' table. */
public final class BatchMerge {
    private BatchMerge() {
    }

    /** Writes the merged outputs of {@code dir} and returns a one-line report (empty when the command has none). */
    public static String write(Path dir) throws IOException {
        return switch (BatchPlan.read(dir).command()) {
            case "sweep" -> SweepTable.write(dir);
            case "fit" -> FitTable.write(dir);
            default -> "";
        };
    }
}
