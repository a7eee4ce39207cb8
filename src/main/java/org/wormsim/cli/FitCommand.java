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

    @Option(names = "--joint-group", paramLabel = "K", description = "Compare the bend and angular-velocity profiles as"
            + " sums over runs of K consecutive joints (default 1: joint by joint; 6: the preset tests' four groups).")
    private int jointGroup = 1;

    @CommandLine.Mixin
    private FitSearchOptions search = new FitSearchOptions();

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
        Evaluator evaluator = new Evaluator(space, ts, Objective.of(weights, jointGroup), search.length());
        FitSession session = new FitSession(evaluator, search.settings(), model.describe(), model.baseFit(), out);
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

    /** With {@code --slurm}: one fit per {@code --target} (own --frames, --motion, --id) in DIR/NAME/, one array job; fits.csv merges. */
    private int submitToSlurm(PrintWriter o) throws IOException {
        java.util.Set<String> ids = new java.util.HashSet<>();
        List<BatchPlan.PlanItem> items = new ArrayList<>();
        for (FitTargetOptions a : targets) {
            String id = BatchPlan.PlanItem.id(a.name(), ids);
            List<String> args = new ArrayList<>(List.of("fit"));
            args.addAll(a.args());
            args.addAll(CommandArgs.given(spec, CommandArgs.BATCH));
            if (!search.threadsGiven()) {
                args.addAll(List.of("--threads", String.valueOf(slurm.cpus())));
            }
            args.addAll(List.of("--out", CommandItem.staging(out, id).toString()));
            items.add(new BatchPlan.PlanItem(id, args, id));
        }
        return SlurmSubmission.submit(out, "fit", items, folder.start(), slurm, o);
    }
}
