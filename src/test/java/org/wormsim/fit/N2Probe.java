package org.wormsim.fit;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/**
 * Measurement harness for the n2 preset's fit (not a unit test): runs a model as {@code
 * scripts/fit-n2.sh} scores it (Fang-Yen et al.'s eight viscosities, each in its own medium, and S1's
 * forward stretch on agar, 20 s runs with 6 s of warm-up) and prints one line: each viscosity's
 * frequency and wavelength off the real worms' (%), and on agar the frequency, wavelength, amplitude,
 * speed in body lengths a second and the bend's standard deviation per group of six joints against
 * S1's (the groups N2AgarPresetTest checks). A line takes about 2 s, so settings can be scanned
 * by hand:
 *
 * <pre>
 * mvn -q -B -o test-compile &amp;&amp; scripts/s1-forward-stretch.sh out/n2
 * java -cp target/wormsim.jar:target/test-classes org.wormsim.fit.N2Probe \
 *     out/n2/skeletons/Video_S1_omega_turn.skeleton.csv [config=FILE] [key=value …]
 * </pre>
 *
 * Without {@code config=} the model is {@code --preset n2}; every {@code key=value} is a {@code --set}.
 * With {@code -DperJoint=true} a second line gives each joint's bend sd, the model's against S1's.
 */
public final class N2Probe {
    private N2Probe() {
    }

    public static void main(String[] args) {
        Path config = null;
        List<String> sets = new ArrayList<>();
        for (int i = 1; i < args.length; i++) {
            if (args[i].startsWith("config=")) {
                config = Path.of(args[i].substring("config=".length()));
            } else {
                sets.add(args[i]);
            }
        }
        WormConfig cfg = config == null ? ModelConfigs.loader().load("n2", null, sets)
                : ModelConfigs.loader().load(null, config, sets);
        List<Target> targets = new ArrayList<>(Targets.loadAll(Targets.Spec.of(Path.of("data/targets/fang-yen-2010.json"), null)));
        targets.addAll(Targets.loadAll(Targets.Spec.of(Path.of(args[0]), null)));
        Evaluator ev = new Evaluator(new ParameterSpace(ModelConfigs.loader().defaultsTree(),
                List.of(FreeParameter.parse("cpg.intervalMs=80:200"))), targets,
                new Objective(Objective.defaultWeights()), new Evaluator.RunLength(20, 6));
        List<ClipFeatures> m = ev.clipFeatures(cfg);
        StringBuilder line = new StringBuilder("fluids (frequency/wavelength %):");
        for (int i = 0; i < targets.size() - 1; i++) {
            Target t = targets.get(i);
            line.append(String.format(Locale.ROOT, " %.0f:%+.0f/%+.0f", t.medium().viscosityMPaS(),
                    off(m.get(i).frequencyHz(), t, Feature.FREQUENCY), off(m.get(i).wavelengthBodyLengths(), t, Feature.WAVELENGTH)));
        }
        Target s1 = targets.get(targets.size() - 1);
        ClipFeatures c = m.get(m.size() - 1);
        double lengths = c.meanForwardSpeedUmPerS() / c.stats().get("length_" + c.unit().token()).mean();
        line.append(String.format(Locale.ROOT, " | agar: frequency %+.0f, wavelength %+.0f, amplitude %+.0f, L/s %+.0f; bends",
                off(c.frequencyHz(), s1, Feature.FREQUENCY), off(c.wavelengthBodyLengths(), s1, Feature.WAVELENGTH),
                off(c.amplitudePercent(), s1, Feature.AMPLITUDE), off(lengths, s1, Feature.SPEED_L)));
        double[] real = s1.goals().get(Feature.BEND).values();
        for (int g = 0; g < real.length / 6; g++) {
            double sim = 0;
            double goal = 0;
            for (int j = 6 * g; j < 6 * g + 6; j++) {
                sim += c.bendStats(j + 1).sd();
                goal += real[j];
            }
            line.append(String.format(Locale.ROOT, " J%d-%d %+.0f", 6 * g + 1, 6 * g + 6, 100 * (sim / goal - 1)));
        }
        System.out.println(line);
        if (Boolean.getBoolean("perJoint")) {
            StringBuilder pj = new StringBuilder("bend sd per joint, rad (sim/S1):");
            for (int j = 0; j < real.length; j++) {
                pj.append(String.format(Locale.ROOT, " %d:%.3f/%.3f", j + 1, c.bendStats(j + 1).sd(), real[j]));
            }
            System.out.println(pj);
        }
    }

    private static double off(double sim, Target t, Feature f) {
        return 100 * (sim / t.goals().get(f).values()[0] - 1);
    }
}
