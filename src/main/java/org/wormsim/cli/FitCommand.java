package org.wormsim.cli;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.base.ExitCode;
import org.wormsim.batch.BatchPlan;
import org.wormsim.batch.CommandItem;
import org.wormsim.fit.Evaluator;
import org.wormsim.fit.FitRun;
import org.wormsim.fit.FitSession;
import org.wormsim.fit.FreeParameter;
import org.wormsim.fit.Objective;
import org.wormsim.fit.ParameterSpace;
import org.wormsim.fit.Target;
import org.wormsim.fit.Targets;
import org.wormsim.io.ModelConfigs;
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
    @ArgGroup(exclusive = false, multiplicity = "1..*")
    private List<FitTargetOptions> targets;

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

    @CommandLine.Mixin
    private ResumeOptions folder = new ResumeOptions();

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @CommandLine.Mixin
    private SlurmCliOptions slurm = new SlurmCliOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter o = spec.commandLine().getOut();
        if (slurm.slurm) {
            return submitToSlurm(o);
        }
        List<Target> ts = new ArrayList<>();
        for (FitTargetOptions a : targets) {
            ts.addAll(Targets.loadAll(a.spec()));
        }
        ObjectNode base = model.tree();
        var env = ModelConfigs.loader().bind(base).environment();
        List<FreeParameter> defaults = noDefaults ? null
                : ParameterSpace.defaults(ModelConfigs.defaults(), env.law(), env.immersed());
        ParameterSpace space = new ParameterSpace(base, ParameterSpace.choose(defaults,
                free.stream().map(FreeParameter::parse).toList(), fix));
        Evaluator evaluator = new Evaluator(space, ts, new Objective(Objective.weights(weights)),
                new Evaluator.RunLength(seconds, warmup));
        FitRun.Settings settings = new FitRun.Settings(evaluations, minutes, seed,
                threads == null ? Runtime.getRuntime().availableProcessors() : threads, sigma);
        FitSession session = new FitSession(evaluator, settings, model.describe(), out);
        session.prepare(folder.resume(), folder.force());
        session.targetLines().forEach(o::println);
        o.flush();
        FitSession.Outcome r;
        try (ProgressBar bar = ProgressBar.onTerminal(spec.commandLine().getErr(), "fit")) {
            r = session.run(folder.resume(), (done, budget, evals, best) -> bar.progress(done / (double) budget,
                    String.format(Locale.ROOT, "best J %.4g, %d runs", best, evals)));
        }
        o.print(r.summary());
        o.flush();
        return r.interrupted() ? ExitCode.PARTIAL.code() : 0;
    }

    /**
     * With {@code --slurm}: one independent fit per {@code --target} (with its own --frames,
     * --motion, --id), each {@code DIR/NAME/} a fit folder, as one array job; {@code fits.csv} merges.
     */
    private int submitToSlurm(PrintWriter o) throws IOException {
        java.util.Set<String> ids = new java.util.HashSet<>();
        List<BatchPlan.PlanItem> items = new ArrayList<>();
        for (FitTargetOptions a : targets) {
            String id = BatchPlan.PlanItem.id(a.name(), ids);
            List<String> args = new ArrayList<>(List.of("fit"));
            args.addAll(a.args());
            args.addAll(CommandArgs.given(spec, CommandArgs.BATCH));
            if (threads == null) {
                args.addAll(List.of("--threads", String.valueOf(slurm.cpus())));
            }
            args.addAll(List.of("--out", CommandItem.staging(out, id).toString()));
            items.add(new BatchPlan.PlanItem(id, args, id));
        }
        return SlurmSubmission.submit(out, "fit", items, folder.start(), slurm, o);
    }
}
