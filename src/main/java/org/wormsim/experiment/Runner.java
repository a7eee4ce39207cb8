package org.wormsim.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.BiFunction;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.sim.ProgressListener;

/**
 * Runs an experiment's variants on a pool of threads (each run is deterministic, so the results do
 * not depend on the thread count) and measures each with {@link MeasuredRun}.
 */
final class Runner {
    private final MeasuredRun.Plan plan;
    private final int threads;

    /**
     * @param plan duration, warm-up, frame rate of every run
     * @param threads runs in parallel, ≥ 1
     */
    Runner(MeasuredRun.Plan plan, int threads) {
        this.plan = plan;
        this.threads = Math.max(1, threads);
    }

    /** Runs every variant, each measured with {@code planOf}'s plan for it (given this runner's base plan). */
    List<Outcome> run(List<Variant> variants, BiFunction<Variant, MeasuredRun.Plan, MeasuredRun.Plan> planOf,
            ProgressListener progress) {
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        try {
            List<Future<Outcome>> fs = new ArrayList<>();
            for (Variant v : variants) {
                fs.add(pool.submit(() -> {
                    MeasuredRun.Result r = MeasuredRun.run(v.config(), planOf.apply(v, plan));
                    return new Outcome(v, r.features(), r.features() == null ? null : r.measured(),
                            r.complete() ? null : r.recording().failure().getMessage());
                }));
            }
            List<Outcome> out = new ArrayList<>();
            for (Future<Outcome> f : fs) {
                out.add(f.get());
                progress.progress(out.size() / (double) variants.size());
            }
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("experiment interrupted", e);
        } catch (ExecutionException e) {
            throw e.getCause() instanceof RuntimeException re ? re : new IllegalStateException(e.getCause());
        } finally {
            pool.shutdownNow();
        }
    }
}
