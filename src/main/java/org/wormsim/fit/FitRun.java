package org.wormsim.fit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import org.wormsim.base.Bounds;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.base.Version;
import org.wormsim.io.ModelConfigs;

/**
 * One fit, start to finish: the CMA-ES search ({@link CmaesSearch}) over an {@link Evaluator},
 * generations evaluated on a pool of threads, every evaluation appended to
 * {@code evaluations.csv} ({@link EvaluationLog}) and the best so far kept in {@code fitted.json}
 * (rewritten atomically whenever it improves, so an interrupted fit leaves a valid best). With
 * resume, the log is read back and the search replays from it to exactly where it stopped. Results
 * depend on the seed and the budget in evaluations, not on the number of threads.
 */
public final class FitRun {
    public static final String FITTED = "fitted.json";
    public static final String EVALUATIONS = "evaluations.csv";

    /**
     * Search settings.
     *
     * @param evaluations objective calls allowed (cache hits included), ≥ 2
     * @param minutes wall-clock limit, or ≤ 0 for none (a limit makes the result depend on speed)
     * @param seed seed of the optimiser's random stream
     * @param threads evaluations run in parallel, ≥ 1
     * @param sigma initial CMA-ES step size in unit-cube coordinates, in (0, 1]
     */
    public record Settings(int evaluations, double minutes, long seed, int threads, double sigma) {
        /** Most evaluations a fit may ask for. */
        public static final int MAX_EVALUATIONS = 100_000_000;
        /** Longest wall-time limit, minutes: a year. */
        public static final double MAX_MINUTES = 525_600;

        public Settings {
            if (evaluations < 2) {
                throw new InputException("--evaluations: must be >= 2, got " + evaluations);
            }
            if (evaluations > MAX_EVALUATIONS) {
                throw new InputException("--evaluations: must be <= " + MAX_EVALUATIONS + " (a year of simulations at"
                        + " several a second), got " + evaluations);
            }
            if (!(minutes >= 0) || minutes > MAX_MINUTES) {
                throw new InputException("--minutes: must be 0 (no limit) or up to " + (long) MAX_MINUTES
                        + " (a year), got " + minutes);
            }
            Bounds.check("--threads", threads, 1, Bounds.MAX_THREADS, "more threads than a machine's cores only cost memory");
            if (!(sigma > 0) || sigma > 1) {
                throw new InputException("--sigma: must be in (0, 1], got " + sigma);
            }
        }
    }

    /** What the fit is doing, for a progress display. */
    public interface Progress {
        /**
         * @param done objective calls so far (of {@code budget})
         * @param evaluations simulations run so far
         * @param best best objective so far
         */
        void update(int done, int budget, int evaluations, double best);
    }

    /**
     * The outcome.
     *
     * @param best the best evaluation
     * @param evaluations simulations in the log
     * @param calls objective calls the search made
     * @param stopped whether the wall-clock limit or an interruption ended it
     * @param history objective of every evaluation, in order (for the convergence plot)
     */
    public record Result(Evaluator.Evaluation best, int evaluations, int calls, boolean stopped, List<Double> history) {
    }

    private final Evaluator evaluator;
    private final Settings settings;
    private final Path dir;
    private final ObjectNode provenance;
    private final AtomicBoolean interrupted = new AtomicBoolean();

    /**
     * @param provenance what produced this fit (program, version, settings, targets), written as the
     *     {@code @fit} key of {@code fitted.json}
     */
    public FitRun(Evaluator evaluator, Settings settings, Path dir, ObjectNode provenance) {
        this.evaluator = evaluator;
        this.settings = settings;
        this.dir = dir;
        this.provenance = provenance.deepCopy();
    }

    /** Asks a running fit to stop after the evaluations in progress (e.g. from a shutdown hook). */
    public void interrupt() {
        interrupted.set(true);
    }

    /** Whether {@link #interrupt} was called. */
    public boolean interrupted() {
        return interrupted.get();
    }

    /** Names of the objective terms, as the log's {@code z2:} columns. */
    List<String> termNames() {
        List<String> n = new ArrayList<>();
        for (Target t : evaluator.targets()) {
            for (Feature f : t.goals().keySet()) {
                n.add(t.name() + ":" + f.shortName());
            }
        }
        return n;
    }

    public Result run(boolean resume, Progress progress) throws IOException {
        ParameterSpace space = evaluator.space();
        List<String> terms = termNames();
        int population = CmaesSearch.defaultPopulation(space.dimension());
        CmaesSearch search = new CmaesSearch(space.start(), settings.sigma(), population, settings.seed(),
                settings.evaluations());
        List<Double> history = new ArrayList<>();
        Evaluator.Evaluation[] best = new Evaluator.Evaluation[1];
        double[] bestValue = {Double.POSITIVE_INFINITY};
        long start = System.nanoTime();
        ExecutorService pool = Executors.newFixedThreadPool(settings.threads(), r -> {
            Thread t = new Thread(r, "wormsim-fit");
            t.setDaemon(true);
            return t;
        });
        try (EvaluationLog log = new EvaluationLog(dir.resolve(EVALUATIONS), space.parameters(), terms)) {
            if (resume) {
                for (EvaluationLog.Row row : log.readBack()) {
                    search.remember(row.point(), row.objective());
                    history.add(row.objective());
                    bestValue[0] = Math.min(bestValue[0], row.objective());
                }
            } else {
                java.nio.file.Files.deleteIfExists(dir.resolve(EVALUATIONS));
            }
            log.open();
            CmaesSearch.Result r = search.run(points -> {
                List<Evaluator.Evaluation> evals = evaluateAll(pool, points);
                double[] values = new double[evals.size()];
                try {
                    log.append(evals, terms);
                    for (int i = 0; i < evals.size(); i++) {
                        Evaluator.Evaluation e = evals.get(i);
                        values[i] = e.score().value();
                        history.add(values[i]);
                        if (values[i] < bestValue[0]) {
                            bestValue[0] = values[i];
                            best[0] = e;
                            writeFitted(e);
                        }
                    }
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
                progress.update(Math.min(settings.evaluations(), history.size()), settings.evaluations(),
                        log.rows(), bestValue[0]);
                return values;
            }, () -> interrupted.get()
                    || settings.minutes() > 0 && (System.nanoTime() - start) / 6e10 > settings.minutes());
            Evaluator.Evaluation winner = best[0];
            if (winner == null || !java.util.Arrays.equals(winner.point(), r.best())) {
                // the best point came from the resumed log: evaluate it again (deterministic) to report it
                winner = evaluator.evaluate(r.best());
                writeFitted(winner);
            }
            return new Result(winner, log.rows(), r.calls(), r.stopped(), history);
        } catch (UncheckedIOException e) {
            throw e.getCause();
        } finally {
            pool.shutdownNow();
        }
    }

    private List<Evaluator.Evaluation> evaluateAll(ExecutorService pool, List<double[]> points) {
        List<Future<Evaluator.Evaluation>> fs = new ArrayList<>();
        for (double[] p : points) {
            fs.add(pool.submit(() -> evaluator.evaluate(p)));
        }
        List<Evaluator.Evaluation> out = new ArrayList<>();
        for (Future<Evaluator.Evaluation> f : fs) {
            try {
                out.add(f.get());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("fit interrupted", e);
            } catch (ExecutionException e) {
                throw e.getCause() instanceof RuntimeException re ? re : new IllegalStateException(e.getCause());
            }
        }
        return out;
    }

    /** Writes {@code fitted.json}: the keys that differ from the default model, and the {@code @fit} provenance. */
    private void writeFitted(Evaluator.Evaluation e) throws IOException {
        ObjectNode out = Json.mapper().createObjectNode();
        ObjectNode fit = provenance.deepCopy();
        fit.put("objective", e.score().value());
        fit.put("complete", e.ok());
        ObjectNode values = fit.putObject("values");
        e.values().forEach(values::put);
        out.set("@fit", fit);
        ObjectNode diff = difference(ModelConfigs.loader().defaultsTree(), evaluator.space().tree(e.point()));
        out.setAll(diff);
        AtomicFile.writeJson(dir.resolve(FITTED), out);
    }

    /** The parts of {@code b} that differ from {@code a} (objects recursively, arrays whole). */
    static ObjectNode difference(ObjectNode a, ObjectNode b) {
        ObjectNode d = Json.mapper().createObjectNode();
        Iterator<Map.Entry<String, JsonNode>> it = b.fields();
        while (it.hasNext()) {
            Map.Entry<String, JsonNode> e = it.next();
            JsonNode av = a.get(e.getKey());
            JsonNode bv = e.getValue();
            if (av != null && av.isObject() && bv.isObject()) {
                ObjectNode sub = difference((ObjectNode) av, (ObjectNode) bv);
                if (!sub.isEmpty()) {
                    d.set(e.getKey(), sub);
                }
            } else if (av == null || !same(av, bv)) {
                d.set(e.getKey(), bv);
            }
        }
        return d;
    }

    private static boolean same(JsonNode a, JsonNode b) {
        if (a.isNumber() && b.isNumber()) {
            return a.asDouble() == b.asDouble();
        }
        if (a instanceof ArrayNode x && b instanceof ArrayNode y) {
            if (x.size() != y.size()) {
                return false;
            }
            for (int i = 0; i < x.size(); i++) {
                if (!same(x.get(i), y.get(i))) {
                    return false;
                }
            }
            return true;
        }
        return a.equals(b);
    }

    /** The program and version, for provenance. */
    public static ObjectNode provenance() {
        ObjectNode p = Json.mapper().createObjectNode();
        p.put("program", "wormsim fit");
        p.put("version", Version.get());
        return p;
    }
}
