package org.wormsim.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;

/**
 * A claim of the paper, or a comparison with a real clip, turned into runs: the variants to simulate, and what their measured gaits
 * show (docs/VALIDATION.md).
 */
public interface Experiment {
    /** The name on the command line, e.g. {@code tail-whip}. */
    String name();

    /** The claim under test, in one sentence. */
    String claim();

    /** The variants, derived from {@code base} (the paper's defaults unless a preset or config says otherwise). */
    List<Variant> variants(WormConfig base);

    /**
     * The preset the experiment starts from when the user names none: the paper's model for the
     * paper's claims, or null for the default model.
     */
    default String defaultPreset() {
        return "paper";
    }

    /** How long and how finely one variant is measured; {@code base} is the command line's plan. */
    default MeasuredRun.Plan plan(Variant v, MeasuredRun.Plan base) {
        return base;
    }

    /**
     * Writes the experiment's plots into {@code dir} and returns its findings: named figures (for
     * tests and docs) in the order they should be printed.
     */
    Map<String, Double> analyse(List<Outcome> outcomes, Path dir) throws IOException;

    /** The experiments the command line knows. */
    static List<Experiment> all() {
        return List.of(new TailWhip(), new CpgTiming(), new FrictionRatio(), new GaitAdaptation(), new Escape());
    }

    /** The experiment called {@code name}; an error lists the known ones. */
    static Experiment named(String name) {
        return all().stream().filter(x -> x.name().equals(name)).findFirst().orElseThrow(() -> new InputException(
                "experiment " + name + ": unknown (known: " + String.join(", ", all().stream().map(Experiment::name).toList())
                        + ")"));
    }
}
