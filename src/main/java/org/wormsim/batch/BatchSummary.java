package org.wormsim.batch;

import java.io.PrintWriter;
import java.util.List;

/**
 * What became of a batch: how many items ran or were skipped, and each failure with its one-line
 * reason, in the items' order.
 *
 * @param total items in the batch
 * @param skipped items skipped as up to date
 * @param failures the failed items, in batch order
 */
public record BatchSummary(int total, int skipped, List<Failure> failures) {
    /** Exit code of a batch with failed items (the others finished). */
    public static final int EXIT_PARTIAL = 1;

    /** One failed item and why. */
    public record Failure(String id, String message) {
    }

    public BatchSummary {
        failures = List.copyOf(failures);
    }

    /** 0 when every item is done, {@link #EXIT_PARTIAL} otherwise. */
    public int exitCode() {
        return failures.isEmpty() ? 0 : EXIT_PARTIAL;
    }

    /** Prints {@code "N of M NOUN done, K failed"} and one {@code FAILED} line per failure. */
    public void print(PrintWriter out, String noun) {
        out.println((total - failures.size()) + " of " + total + " " + noun + " done, " + failures.size() + " failed"
                + (skipped > 0 ? " (" + skipped + " up to date, skipped)" : "") + (failures.isEmpty() ? "" : ":"));
        for (Failure f : failures) {
            out.println("  FAILED " + f.message());
        }
        out.flush();
    }
}
