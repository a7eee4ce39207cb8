package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

/**
 * The merged outputs of a batch folder, by the command that made it: a sweep's table and plots,
 * fits' table. An item whose result cannot be trusted (failed, corrupt status or output, missing)
 * keeps its row, marked so, and is named in the report; it makes the merge incomplete. A done
 * item whose result cannot be read is recorded as failed, so {@code --resume} redoes it.
 */
public final class BatchMerge {
    /**
     * What a merge wrote.
     *
     * @param line the one-line report (empty when the command has no merged outputs)
     * @param leftOut each item whose result is not in the merged outputs, as {@code ID (STATE: why)}
     */
    public record Merged(String line, List<String> leftOut) {
        public Merged {
            leftOut = List.copyOf(leftOut);
        }

        /** True when every item's result is in the merged outputs. */
        public boolean complete() {
            return leftOut.isEmpty();
        }

        /** The report line, then a {@code NOT MERGED} line per item left out. */
        public String text() {
            StringBuilder b = new StringBuilder(line);
            for (String s : leftOut) {
                b.append(b.length() > 0 ? "\n" : "").append("  NOT MERGED ").append(s);
            }
            return b.toString();
        }
    }

    private BatchMerge() {
    }

    /** Writes the merged outputs of {@code dir}. */
    public static Merged write(Path dir) throws IOException {
        return switch (BatchPlan.read(dir).command()) {
            case "sweep" -> SweepTable.write(dir);
            case "fit" -> FitTable.write(dir);
            default -> new Merged("", List.of());
        };
    }

    /**
     * The state an item's row gets when its result is not used ({@code failed}, {@code corrupt},
     * {@code missing}) and why, from its ledger status; {@code why} overrides the reason.
     */
    static String[] notUsed(Optional<Ledger.Status> status, String why) {
        if (status.isEmpty()) {
            return new String[] {"missing", why == null ? "not run" : why};
        }
        Ledger.Status s = status.get();
        String state = s.state() == Ledger.State.DONE ? "corrupt" : s.state().name().toLowerCase(java.util.Locale.ROOT);
        return new String[] {state, why != null ? why : s.message()};
    }
}
