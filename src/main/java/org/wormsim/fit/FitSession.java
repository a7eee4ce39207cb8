package org.wormsim.fit;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Interruption;
import org.wormsim.base.Json;
import org.wormsim.base.OutputLock;
import org.wormsim.sim.RunOutput;

/**
 * A fit in its output folder, as {@code wormsim fit} runs it: {@code fit.json} holds the settings
 * from the start (the targets and what each offers, the free parameters, the weights, the model)
 * and the result at the end; {@link FitRun} searches, writing {@code evaluations.csv} and
 * {@code fitted.json} as it goes; {@code report/} gets the plots. A resumed fit must have the
 * settings its log was made with, but for the budget. An interruption (Ctrl-C, a job's end;
 * {@link Interruption}) stops the search after the generation under way and writes
 * {@code fit.json}, and the command ends (exit 1); {@code --resume} then continues. A lock
 * ({@link OutputLock}) keeps a second fit out of the folder.
 */
public final class FitSession {
    /** What became of the fit: the summary to print, and whether an interruption cut it short. */
    public record Outcome(String summary, boolean interrupted) {
    }

    private final Evaluator evaluator;
    private final FitRun.Settings settings;
    private final Path out;
    private final ObjectNode settingsJson;
    /** Held from {@link #prepare} to the end of {@link #run}: one writer per fit folder. */
    private OutputLock lock;

    /**
     * @param evaluator the targets, the free parameters, the objective and the run length
     * @param settings the search's settings
     * @param model how the base model was chosen (the command's model options), for provenance
     * @param out the fit's folder
     */
    public FitSession(Evaluator evaluator, FitRun.Settings settings, String model, Path out) {
        this(evaluator, settings, model, null, out);
    }

    /**
     * As {@link #FitSession(Evaluator, FitRun.Settings, String, Path)}, for a base model that was
     * itself fitted.
     *
     * @param baseFit the {@code @fit} block of the fitted model this fit starts from, kept in this
     *     fit's provenance as {@code base}; null for none
     */
    public FitSession(Evaluator evaluator, FitRun.Settings settings, String model, JsonNode baseFit, Path out) {
        if (!evaluator.objective().hasTerms(evaluator.targets())) {
            throw new InputException("--target: no target offers a feature of positive weight");
        }
        this.evaluator = evaluator;
        this.settings = settings;
        this.out = out;
        this.settingsJson = settingsJson(model);
        if (baseFit != null) {
            settingsJson.set("base", baseFit.deepCopy());
        }
    }

    /** One line per target: {@code target NAME: DESCRIPTION} and what it is used for. */
    public List<String> targetLines() {
        List<String> lines = new ArrayList<>();
        for (Target t : evaluator.targets()) {
            lines.add("target " + t.name() + ": " + t.description());
            lines.add("  uses " + String.join(", ", t.goals().keySet().stream().map(Feature::shortName).toList())
                    + (t.unusable().isEmpty() ? "" : "; not " + describe(t.unusable())));
        }
        return lines;
    }

    /**
     * Prepares the folder: with {@code resume} checks it holds this fit, else creates it
     * ({@code force}: replacing what it holds) and writes the settings into {@code fit.json}.
     */
    public void prepare(boolean resume, boolean force) throws IOException {
        lock = OutputLock.acquire("--out", out);
        try {
            check(resume, force);
        } catch (IOException | RuntimeException e) {
            lock.close();
            throw e;
        }
    }

    private void check(boolean resume, boolean force) throws IOException {
        Path fitJson = out.resolve("fit.json");
        if (!resume) {
            RunOutput.prepare(out, force);
            AtomicFile.writeJson(fitJson, settingsJson);
            return;
        }
        if (!Files.isRegularFile(out.resolve(FitRun.EVALUATIONS)) || !Files.isRegularFile(fitJson)) {
            throw new InputException("--resume: " + out + " holds no fit to resume (evaluations.csv and fit.json)");
        }
        JsonNode before = Json.mapper().readTree(Files.readString(fitJson));
        JsonNode now = Json.mapper().readTree(Json.mapper().writeValueAsString(settingsJson));
        for (String key : new String[] {"model", "settings", "free", "weights", "targets"}) {
            JsonNode a = before.path(key).deepCopy();
            JsonNode b = now.path(key).deepCopy();
            if (a instanceof ObjectNode x && b instanceof ObjectNode y) {
                x.remove("evaluations");
                y.remove("evaluations");
            }
            if (!a.equals(b)) {
                throw new InputException("--resume: " + key + " differ from those of the fit in " + out
                        + " (" + fitJson + "); only --evaluations, --minutes and --threads may change");
            }
        }
    }

    /**
     * Runs the search ({@code resume}: from the folder's log) to the end of its budget or until
     * interrupted, then writes the result into {@code fit.json} and, unless interrupted, the report.
     */
    public Outcome run(boolean resume, FitRun.Progress progress) throws IOException {
        FitRun run = new FitRun(evaluator, settings, out, settingsJson);
        CountDownLatch finished = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            run.interrupt();
            try {
                finished.await(2, TimeUnit.MINUTES);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "wormsim-fit-interrupt");
        try (Interruption signals = Interruption.onInterrupt(run::interrupt, hook)) {
            long t0 = System.nanoTime();
            FitRun.Result r = run.run(resume, progress);
            double wallS = (System.nanoTime() - t0) / 1e9;
            FitReportData report = FitReportData.of(evaluator, r);
            AtomicFile.writeJson(out.resolve("fit.json"), resultJson(r, report, wallS));
            if (run.interrupted()) {
                // the user wants the prompt back (or the JVM is shutting down): --resume writes the plots
                return new Outcome(report.summaryText(out, wallS) + "  interrupted: no report; --resume continues the fit\n",
                        true);
            }
            report.write(out.resolve("report"), wallS);
            return new Outcome(report.summaryText(out, wallS), false);
        } finally {
            finished.countDown();
            if (lock != null) {
                lock.close();
            }
        }
    }

    private ObjectNode resultJson(FitRun.Result r, FitReportData report, double wallS) {
        ObjectNode fitJson = settingsJson.deepCopy();
        ObjectNode res = fitJson.putObject("result");
        res.put("objective", r.best().score().value());
        res.put("evaluations", r.evaluations());
        res.put("objectiveCalls", r.calls());
        res.put("stoppedEarly", r.stopped());
        res.put("wallSeconds", Math.round(wallS * 10) / 10.0);
        res.put("evaluationsPerMinute", Math.round(r.evaluations() * 60 / wallS));
        res.set("features", report.featuresJson());
        ObjectNode fittedValues = res.putObject("parameters");
        r.best().values().forEach(fittedValues::put);
        return fitJson;
    }

    private ObjectNode settingsJson(String model) {
        ObjectNode n = FitRun.provenance();
        n.put("model", model);
        ObjectNode s = n.putObject("settings");
        s.put("evaluations", settings.evaluations());
        s.put("seed", settings.seed());
        s.put("sigma", settings.sigma());
        s.put("seconds", evaluator.length().seconds());
        s.put("warmupS", evaluator.length().warmupS());
        if (evaluator.objective().jointsPerGroup() > 1) {
            s.put("jointsPerGroup", evaluator.objective().jointsPerGroup());
        }
        ArrayNode fr = n.putArray("free");
        for (FreeParameter p : evaluator.space().parameters()) {
            fr.add(p.toString());
        }
        ObjectNode w = n.putObject("weights");
        // a turn feature's weight is listed where a target offers it, so other fits' settings read as before
        boolean turns = evaluator.targets().stream().anyMatch(t -> t.turn() != null);
        for (Feature f : Feature.values()) {
            if (turns || !f.turn()) {
                w.put(f.shortName(), evaluator.objective().weight(f));
            }
        }
        ArrayNode tj = n.putArray("targets");
        for (Target t : evaluator.targets()) {
            ObjectNode x = tj.addObject();
            x.put("name", t.name());
            x.put("description", t.description());
            ArrayNode uses = x.putArray("uses");
            t.goals().forEach((f, g) -> uses.add(f.shortName() + " (scale: " + g.basis() + ")"));
            ObjectNode not = x.putObject("notUsed");
            t.unusable().forEach((f, why) -> not.put(f.shortName(), why));
        }
        return n;
    }

    private static String describe(Map<Feature, String> unusable) {
        List<String> s = new ArrayList<>();
        unusable.forEach((f, why) -> s.add(f.shortName() + " (" + why + ")"));
        return String.join("; ", s);
    }
}
