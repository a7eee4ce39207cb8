package org.wormsim.batch;

import java.io.IOException;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import org.wormsim.base.InputException;
import org.wormsim.base.UserException;
import org.wormsim.sim.ProgressListener;

/**
 * Runs the items of a batch, on one thread or several: skips those up to date unless forced,
 * reports each item's line on {@code out} and each failure as one {@code wormsim: } line on
 * {@code err}, lets one bad item fail alone, and returns the summary in the items' order. Which
 * items run and what they write does not depend on the thread count; only the order of the lines
 * does.
 */
public final class BatchRunner {
    /** Whether items up to date are redone. */
    public enum Mode {
        /** Run only the items not up to date (missing, failed, stale). */
        SKIP_DONE,
        /** Run every item. */
        FORCE
    }

    private final PrintWriter out;
    private final PrintWriter err;
    private final ProgressListener progress;

    public BatchRunner(PrintWriter out, PrintWriter err, ProgressListener progress) {
        this.out = out;
        this.err = err;
        this.progress = progress;
    }

    /** Runs {@code items} with {@code threads} (≥ 1) at a time. */
    public BatchSummary run(List<? extends BatchItem> items, Mode mode, int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be >= 1, got " + threads);
        }
        AtomicInteger finished = new AtomicInteger();
        List<Outcome> outcomes = new ArrayList<>();
        if (threads == 1 || items.size() < 2) {
            for (BatchItem item : items) {
                outcomes.add(runOne(item, mode, finished, items.size()));
            }
        } else {
            ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, items.size()));
            try {
                List<Future<Outcome>> futures = new ArrayList<>();
                for (BatchItem item : items) {
                    futures.add(pool.submit(() -> runOne(item, mode, finished, items.size())));
                }
                for (Future<Outcome> f : futures) {
                    outcomes.add(f.get());
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new InputException("interrupted");
            } catch (ExecutionException e) {
                throw new IllegalStateException("batch item crashed", e.getCause());
            } finally {
                pool.shutdownNow();
            }
        }
        int skipped = 0;
        List<BatchSummary.Failure> failures = new ArrayList<>();
        for (Outcome o : outcomes) {
            if (o.skipped) {
                skipped++;
            }
            if (o.failure != null) {
                failures.add(o.failure);
            }
        }
        return new BatchSummary(items.size(), skipped, failures);
    }

    /** Runs one item alone: a user error propagates (one line, exit 2) instead of becoming a failure. */
    public void runSingle(BatchItem item, Mode mode) throws IOException {
        String line = mode == Mode.SKIP_DONE && item.upToDate() ? item.skippedLine() : item.run();
        report(line);
        progress.progress(1);
    }

    private record Outcome(boolean skipped, BatchSummary.Failure failure) {
    }

    private Outcome runOne(BatchItem item, Mode mode, AtomicInteger finished, int total) {
        String failure = null;
        boolean skipped = false;
        try {
            if (mode == Mode.SKIP_DONE && item.upToDate()) {
                skipped = true;
                report(item.skippedLine());
            } else {
                report(item.run());
            }
        } catch (UserException e) {
            failure = e.getMessage();
        } catch (IOException e) {
            failure = item.id() + ": cannot write outputs: " + e.getMessage();
        } catch (RuntimeException e) {
            failure = item.id() + ": internal error: " + e;
        }
        if (failure != null) {
            synchronized (err) {
                err.println("wormsim: " + failure);
                err.flush();
            }
        }
        progress.progress((double) finished.incrementAndGet() / total);
        return new Outcome(skipped, failure == null ? null : new BatchSummary.Failure(item.id(), failure));
    }

    private void report(String line) {
        synchronized (out) {
            out.println(line);
            out.flush();
        }
    }
}
