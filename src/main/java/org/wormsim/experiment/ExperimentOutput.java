package org.wormsim.experiment;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.OutputFolder;
import org.wormsim.base.Json;
import org.wormsim.base.Version;
import org.wormsim.io.Decimal;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.sim.ProgressListener;

/**
 * Runs an {@link Experiment} and writes its folder: {@code results.csv} (every variant's settings
 * and gait), {@code findings.json} (the named figures), the experiment's PNG plots,
 * {@code config.json} (the base configuration) and {@code run.json} (program version, settings).
 */
public final class ExperimentOutput {
    /** The findings file every experiment folder holds. */
    public static final String FINDINGS = "findings.json";

    private ExperimentOutput() {
    }

    /** Runs {@code e} from {@code base} and writes {@code dir}; returns the findings. */
    /**
     * As {@link #run}, into the folder {@code out} written as a transaction ({@link OutputFolder}; {@code force}:
     * replacing the folder there).
     */
    public static Map<String, Double> runInto(Experiment e, WormConfig base, MeasuredRun.Plan plan, int threads, Path out,
            boolean force, ProgressListener progress) throws IOException {
        try (OutputFolder folder = OutputFolder.begin("--out", out, force, FINDINGS)) {
            Map<String, Double> findings = run(e, base, plan, threads, folder.dir(), progress);
            folder.commit();
            return findings;
        }
    }

    public static Map<String, Double> run(Experiment e, WormConfig base, MeasuredRun.Plan plan, int threads, Path dir,
            ProgressListener progress) throws IOException {
        List<Outcome> out = new Runner(plan, threads).run(e.variants(base), e::plan, progress);
        Map<String, Double> findings = e.analyse(out, dir);
        AtomicFile.writeString(dir.resolve("results.csv"), csv(out));
        ObjectNode f = Json.mapper().createObjectNode();
        findings.forEach((k, v) -> {
            if (Double.isFinite(v)) {
                f.put(k, v);
            } else {
                f.putNull(k);
            }
        });
        AtomicFile.writeJson(dir.resolve(FINDINGS), f);
        AtomicFile.writeJson(dir.resolve("config.json"), base);
        ObjectNode run = Json.mapper().createObjectNode();
        run.put("program", "wormsim experiment " + e.name());
        run.put("version", Version.get());
        run.put("claim", e.claim());
        run.put("seconds", plan.seconds());
        run.put("warmupS", plan.warmupS());
        run.put("fps", plan.fps());
        run.put("variants", out.size());
        run.put("failed", out.stream().filter(o -> !o.ok()).count());
        AtomicFile.writeJson(dir.resolve("run.json"), run);
        return findings;
    }

    /** The findings as aligned text lines. */
    public static String text(Map<String, Double> findings) {
        StringBuilder b = new StringBuilder();
        findings.forEach((k, v) -> b.append(String.format(Locale.ROOT, "  %-48s %10.4g%n", k, v)));
        return b.toString();
    }

    static String csv(List<Outcome> out) {
        Set<String> keys = new LinkedHashSet<>();
        out.forEach(o -> keys.addAll(o.variant().settings().keySet()));
        StringBuilder b = new StringBuilder("variant");
        keys.forEach(k -> b.append(',').append(k));
        b.append(",frequency_hz,wavelength_body_lengths,amplitude_pct,forward_speed_um_per_s,"
                + "mean_abs_bend_j04_j10_rad,mean_abs_bend_j19_j24_rad,failure\n");
        for (Outcome o : out) {
            b.append(o.variant().label().replace(",", ";"));
            for (String k : keys) {
                b.append(',');
                Double v = o.variant().settings().get(k);
                if (v != null && Double.isFinite(v)) {
                    Decimal.append(b, v, 6);
                }
            }
            double[] g = o.ok() ? new double[] {o.features().frequencyHz(), o.features().wavelengthBodyLengths(),
                o.features().amplitudePercent(), o.features().meanForwardSpeedUmPerS(), o.meanAbsBend(4, 10),
                o.meanAbsBend(19, 24)} : new double[6];
            for (double v : g) {
                b.append(',');
                if (o.ok() && Double.isFinite(v)) {
                    Decimal.append(b, v, 6);
                }
            }
            b.append(',').append(o.ok() ? "" : '"' + o.failure().replace("\"", "'") + '"').append('\n');
        }
        return b.toString();
    }
}
