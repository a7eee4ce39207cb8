package org.wormsim.batch;

import java.io.IOException;

/**
 * One independent unit of a batch: a clip to analyse, a run of a sweep, a fit. Its outputs are
 * written atomically by {@link #run()}, so an item either has complete outputs or none that look
 * complete.
 */
public interface BatchItem {
    /** A name unique in the batch, shown in progress and in the summary. */
    String id();

    /** True when the outputs are complete and current, so the item is skipped unless forced. */
    boolean upToDate() throws IOException;

    /** The line reported for a skipped item. */
    default String skippedLine() {
        return id() + ": up to date, skipped (--force redoes it)";
    }

    /**
     * Runs the item and returns its one-line report. A user error ({@code InputException},
     * {@code ConfigException}) or an I/O error fails this item only.
     */
    String run() throws IOException;
}
