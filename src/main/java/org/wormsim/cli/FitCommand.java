package org.wormsim.cli;

import org.wormsim.io.ModelConfigs;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.wormsim.fit.Evaluator;
import org.wormsim.fit.Feature;
import org.wormsim.fit.FitReportData;
import org.wormsim.fit.FitRun;
import org.wormsim.fit.FreeParameter;
import org.wormsim.fit.Objective;
import org.wormsim.fit.ParameterSpace;
import org.wormsim.fit.Target;
import org.wormsim.fit.Targets;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.sim.RunOutput;
import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code wormsim fit}: fits model parameters to real (or simulated) worms with CMA-ES and writes
 * {@code fitted.json}, {@code evaluations.csv}, {@code fit.json} and a report (docs/FIT.md).
 */
@Command(name = "fit", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Fit the model to target worms (skeletons, WCON, features summaries, literature values).")
public final class FitCommand implements Callable<Integer> {
    /** One {@code --target FILE [--frames from:to]}. */
    static final class TargetArg {
        @Option(names = "--target", required = true, paramLabel = "T",
                description = "Skeleton file, WCON, features summary (*.summary.csv) or literature JSON.")
        Path file;

        @Option(names = "--frames", paramLabel = "FROM:TO", description = "Frames of the preceding skeleton/WCON target (inclusive).")
        String frames;

        @Option(names = "--motion", paramLabel = "all|forward",
                description = "Measure the preceding skeleton/WCON target over its forward stretches only (docs/FEATURES.md).")
        String motion;

        @Option(names = "--id", split = ",", paramLabel = "ID",
                description = "Worm ids of the preceding WCON target (default: every worm, each its own target).")
        List<String> ids = new ArrayList<>();
    }

    @ArgGroup(exclusive = false, multiplicity = "1..*")
    private List<TargetArg> targets;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    private Path out;

    @Option(names = "--free", paramLabel = "KEY=LO:HI[:log|:int]",
            description = "Free a parameter within bounds, added to (or replacing the bounds in) the default set.")
    private List<String> free = new ArrayList<>();

    @Option(names = "--no-default-free", description = "Free only the --free parameters, not the default set.")
    private boolean noDefaults;

    @Option(names = "--fix", paramLabel = "KEY", description = "Keep a parameter of the default set at its configured value.")
    private List<String> fix = new ArrayList<>();

    @Option(names = "--weight", paramLabel = "FEATURE=W",
            description = "Weight of a feature: frequency, wavelength, amplitude, speed, bend, angvel (defaults 1; angvel 0.25).")
    private List<String> weights = new ArrayList<>();

    @Option(names = "--evaluations", defaultValue = "2000", paramLabel = "N",
            description = "Objective evaluations allowed (default ${DEFAULT-VALUE}).")
    private int evaluations;

    @Option(names = "--minutes", defaultValue = "0", paramLabel = "M",
            description = "Stop after M minutes of wall time (0: no limit; a limit makes the result depend on speed).")
    private double minutes;

    @Option(names = "--seed", defaultValue = "1", paramLabel = "N", description = "Seed of the optimiser (default ${DEFAULT-VALUE}).")
    private long seed;

    @Option(names = "--threads", paramLabel = "N", description = "Simulations in parallel (default: all cores). Results do not depend on it.")
    private Integer threads;

    @Option(names = "--seconds", defaultValue = "15", paramLabel = "S", description = "Simulated seconds per evaluation (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", defaultValue = "4", paramLabel = "S", description = "Seconds not measured at the start (default ${DEFAULT-VALUE}).")
    private double warmup;

    @Option(names = "--sigma", defaultValue = "0.25", paramLabel = "S",
            description = "Initial CMA-ES step, as a fraction of each parameter's range (default ${DEFAULT-VALUE}).")
    private double sigma;

    @Option(names = "--resume", description = "Continue the fit in --out from its evaluations.csv.")
    private boolean resume;

    @Option(names = "--force", description = "Write into a non-empty --out, replacing its files.")
    private boolean force;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @CommandLine.Mixin
    private SlurmCliOptions slurm = new SlurmCliOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (slurm.slurm) {
            return submitToSlurm(o);
        }
        List<Target> ts = new ArrayList<>();
        for (TargetArg a : targets) {
            ts.addAll(Targets.loadAll(Targets.Spec.of(a.file, a.frames, a.motion, a.ids)));
        }
        ObjectNode base = model.tree();
        ModelConfigs.loader().bind(base);
        ParameterSpace space = new ParameterSpace(base, freeParameters());
        Objective objective = new Objective(weightMap());
        if (!objective.hasTerms(ts)) {
            throw new InputException("--target: no target offers a feature of positive weight");
        }
        Evaluator evaluator = new Evaluator(space, ts, objective, new Evaluator.RunLength(seconds, warmup));
        FitRun.Settings settings = new FitRun.Settings(evaluations, minutes, seed,
                threads == null ? Runtime.getRuntime().availableProcessors() : threads, sigma);
        ObjectNode settingsJson = settingsJson(ts, space, objective);
        prepareOut(settingsJson);
        for (Target t : ts) {
            o.println("target " + t.name() + ": " + t.description());
            o.println("  uses " + String.join(", ", t.goals().keySet().stream().map(Feature::shortName).toList())
                    + (t.unusable().isEmpty() ? "" : "; not " + describe(t.unusable())));
        }
        o.flush();
        FitRun run = new FitRun(evaluator, settings, out, settingsJson);
        // Ctrl-C: stop after the generation under way, write the report and fit.json, then let the JVM exit
        CountDownLatch finished = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            run.interrupt();
            try {
                finished.await(2, TimeUnit.MINUTES);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "wormsim-fit-interrupt");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            long t0 = System.nanoTime();
            FitRun.Result r;
            try (ProgressBar bar = ProgressBar.onTerminal(err, "fit")) {
                r = run.run(resume, (done, budget, evals, best) -> bar.progress(done / (double) budget,
                        String.format(Locale.ROOT, "best J %.4g, %d runs", best, evals)));
            }
            double wallS = (System.nanoTime() - t0) / 1e9;
            FitReportData report = FitReportData.of(evaluator, r);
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
            AtomicFile.writeJson(out.resolve("fit.json"), fitJson);
            if (run.interrupted()) {
                // the JVM is shutting down: no plots (AWT cannot start now); --resume finishes the fit
                o.print(report.summaryText(out, wallS));
                o.println("  interrupted: no report; --resume continues the fit");
                o.flush();
                return 1;
            }
            report.write(out.resolve("report"), wallS);
            o.print(report.summaryText(out, wallS));
            o.flush();
            return 0;
        } finally {
            finished.countDown();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // the JVM is exiting: the hook is running and now returns
            }
        }
    }

    /**
     * With {@code --slurm}: one independent fit per {@code --target} (with its own --frames,
     * --motion, --id), each {@code DIR/NAME/} a fit folder, as one array job; {@code fits.csv} merges.
     */
    private int submitToSlurm(PrintWriter o) throws IOException {
        if (resume && force) {
            throw new InputException("--resume and --force: choose one");
        }
        java.util.Set<String> ids = SlurmSubmission.ids();
        List<org.wormsim.batch.BatchPlan.PlanItem> items = new ArrayList<>();
        for (TargetArg a : targets) {
            String id = SlurmSubmission.itemId(a.file.getFileName().toString().replaceFirst("\\.[^.]*$", ""), ids);
            List<String> args = new ArrayList<>(List.of("fit", "--target", a.file.toString()));
            if (a.frames != null) {
                args.addAll(List.of("--frames", a.frames));
            }
            if (a.motion != null) {
                args.addAll(List.of("--motion", a.motion));
            }
            if (!a.ids.isEmpty()) {
                args.addAll(List.of("--id", String.join(",", a.ids)));
            }
            args.addAll(CommandArgs.given(spec, CommandArgs.BATCH));
            if (threads == null) {
                args.addAll(List.of("--threads", String.valueOf(slurm.cpus())));
            }
            args.addAll(List.of("--out", org.wormsim.batch.CommandItem.staging(out, id).toString()));
            items.add(new org.wormsim.batch.BatchPlan.PlanItem(id, args, id));
        }
        return SlurmSubmission.submit(out, "fit", items, force ? org.wormsim.batch.BatchFolder.Start.FORCE
                : resume ? org.wormsim.batch.BatchFolder.Start.RESUME : org.wormsim.batch.BatchFolder.Start.FRESH, slurm, o);
    }

    private List<FreeParameter> freeParameters() {
        Map<String, FreeParameter> m = new LinkedHashMap<>();
        if (!noDefaults) {
            var env = model.load().environment();
            for (FreeParameter p : ParameterSpace.defaults(ModelConfigs.defaults(), env.law(), env.immersed())) {
                m.put(p.key(), p);
            }
        }
        for (String f : free) {
            FreeParameter p = FreeParameter.parse(f);
            if (p.key().equals("cpg.intervalMs")) {
                m.remove(ParameterSpace.PERIOD);
            }
            m.put(p.key(), p);
        }
        for (String k : fix) {
            if (m.remove(k) == null) {
                throw new InputException("--fix " + k + ": not a free parameter (free: " + String.join(", ", m.keySet()) + ")");
            }
        }
        return new ArrayList<>(m.values());
    }

    private Map<Feature, Double> weightMap() {
        Map<Feature, Double> w = new EnumMap<>(Objective.defaultWeights());
        for (String s : weights) {
            int eq = s.indexOf('=');
            Feature f = eq > 0 ? Feature.named(s.substring(0, eq).trim()) : null;
            if (f == null) {
                throw new InputException("--weight " + s + ": expected FEATURE=W with FEATURE one of frequency, wavelength,"
                        + " amplitude, speed, bend, angvel");
            }
            try {
                double v = Double.parseDouble(s.substring(eq + 1).trim());
                if (!(v >= 0) || Double.isInfinite(v)) {
                    throw new NumberFormatException();
                }
                w.put(f, v);
            } catch (NumberFormatException e) {
                throw new InputException("--weight " + s + ": the weight must be a number >= 0");
            }
        }
        return w;
    }

    /**
     * Prepares {@code --out} and writes the fit's settings into {@code fit.json} (the result is
     * added at the end). With {@code --resume} the settings must be those the log was made with,
     * but for the budget: the cached objective values are only valid for the same fit.
     */
    private void prepareOut(ObjectNode settings) throws IOException {
        Path fitJson = out.resolve("fit.json");
        if (resume) {
            if (!Files.isRegularFile(out.resolve(FitRun.EVALUATIONS)) || !Files.isRegularFile(fitJson)) {
                throw new InputException("--resume: " + out + " holds no fit to resume (evaluations.csv and fit.json)");
            }
            JsonNode before = Json.mapper().readTree(Files.readString(fitJson));
            JsonNode now = Json.mapper().readTree(Json.mapper().writeValueAsString(settings));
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
            return;
        }
        RunOutput.prepare(out, force);
        AtomicFile.writeJson(fitJson, settings);
    }

    private ObjectNode settingsJson(List<Target> ts, ParameterSpace space, Objective objective) {
        ObjectNode n = FitRun.provenance();
        n.put("model", model.describe());
        ObjectNode s = n.putObject("settings");
        s.put("evaluations", evaluations);
        s.put("seed", seed);
        s.put("sigma", sigma);
        s.put("seconds", seconds);
        s.put("warmupS", warmup);
        ArrayNode fr = n.putArray("free");
        for (FreeParameter p : space.parameters()) {
            fr.add(p.toString());
        }
        ObjectNode w = n.putObject("weights");
        for (Feature f : Feature.values()) {
            w.put(f.shortName(), objective.weight(f));
        }
        ArrayNode tj = n.putArray("targets");
        for (Target t : ts) {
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
