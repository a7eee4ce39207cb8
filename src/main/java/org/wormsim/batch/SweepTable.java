package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.features.Stats;
import org.wormsim.io.Decimal;
import org.wormsim.io.FeatureTables;
import org.wormsim.report.Plots;
import org.wormsim.sim.RunOutput;

/**
 * A sweep folder's merged outputs: {@code sweep.csv}, one row per run in the design's order with
 * its status, its parameter values and its clip features (the per-clip values and the mean of
 * every per-frame feature from the run's {@code worm.summary.csv}, as in {@code features}'
 * {@code clips.csv}); and {@code plots/FEATURE-vs-KEY.png}, each feature against each swept key
 * (per-joint features, {@code bend_jNN} and {@code angvel_jNN}, are in the table only: 48 plots of
 * them a key would bury the others).
 * Made from the files alone, so the same runs give the same bytes wherever they ran.
 */
public final class SweepTable {
    /** The merged table's file name. */
    public static final String CSV = "sweep.csv";
    private static final int DIGITS = 6;
    private static final java.util.regex.Pattern PER_JOINT = java.util.regex.Pattern.compile("_j\\d\\d_");

    private SweepTable() {
    }

    /** Writes {@code sweep.csv} and the plots; a run whose result cannot be trusted keeps its row, marked, and is left out. */
    public static BatchMerge.Merged write(Path dir) throws IOException {
        JsonNode sweep;
        try {
            sweep = Json.mapper().readTree(dir.resolve(Sweep.FILE).toFile());
        } catch (IOException e) {
            throw new InputException(dir.resolve(Sweep.FILE) + ": unreadable: " + e.getMessage());
        }
        List<String> keys = new ArrayList<>();
        sweep.path("keys").forEach(k -> keys.add(k.asText()));
        Ledger ledger = new Ledger(dir);
        List<String> ids = new ArrayList<>();
        List<String> states = new ArrayList<>();
        List<double[]> params = new ArrayList<>();
        List<Map<String, Double>> features = new ArrayList<>();
        Set<String> names = new LinkedHashSet<>();
        List<String> leftOut = new ArrayList<>();
        for (JsonNode run : sweep.path("runs")) {
            String id = run.path("run").asText();
            ids.add(id);
            double[] p = new double[keys.size()];
            for (int j = 0; j < keys.size(); j++) {
                p[j] = run.path(keys.get(j)).asDouble();
            }
            params.add(p);
            Path summary = dir.resolve(Sweep.RUNS).resolve(id).resolve(RunOutput.FEATURES);
            Map<String, Double> row = new LinkedHashMap<>();
            java.util.Optional<Ledger.Status> status = ledger.status(id);
            String why = null;
            if (status.isPresent() && status.get().state() == Ledger.State.DONE) {
                try {
                    FeatureTables.Summary s = FeatureTables.readSummary(summary);
                    row.putAll(s.clipValues());
                    for (Map.Entry<String, Stats> e : s.frameStats().entrySet()) {
                        row.put(e.getKey() + "_mean", e.getValue().mean());
                    }
                } catch (InputException e) {
                    row.clear();
                    why = "done, but its result cannot be read: " + e.getMessage() + "; --resume redoes it";
                    ledger.record(new Ledger.Status(id, Ledger.State.FAILED, -1, why, 0));
                }
            }
            if (status.isPresent() && status.get().state() == Ledger.State.DONE && why == null) {
                states.add("done");
            } else {
                String[] n = BatchMerge.notUsed(status, why);
                states.add(n[0]);
                leftOut.add(id + " (" + n[0] + ": " + n[1] + ")");
            }
            names.addAll(row.keySet());
            features.add(row);
        }
        StringBuilder b = new StringBuilder("run,status");
        keys.forEach(k -> b.append(',').append(k));
        names.forEach(n -> b.append(',').append(n));
        b.append('\n');
        for (int i = 0; i < ids.size(); i++) {
            b.append(ids.get(i)).append(',').append(states.get(i));
            for (double v : params.get(i)) {
                b.append(',').append(v);
            }
            for (String n : names) {
                double v = features.get(i).getOrDefault(n, Double.NaN);
                b.append(',');
                if (Double.isFinite(v)) {
                    Decimal.append(b, v, DIGITS);
                }
            }
            b.append('\n');
        }
        AtomicFile.writeString(dir.resolve(CSV), b.toString());
        int plots = 0;
        AtomicFile.deleteTree(dir.resolve("plots"));
        for (String n : names) {
            if (PER_JOINT.matcher(n).find()) {
                continue;
            }
            for (int j = 0; j < keys.size(); j++) {
                double[] x = new double[ids.size()];
                double[] y = new double[ids.size()];
                for (int i = 0; i < ids.size(); i++) {
                    x[i] = params.get(i)[j];
                    y[i] = features.get(i).getOrDefault(n, Double.NaN);
                }
                Plots.points(n + " against " + keys.get(j), keys.get(j), n, List.of(new Plots.Series(n, x, y)),
                        dir.resolve("plots").resolve(fileName(n) + "-vs-" + fileName(keys.get(j)) + ".png"));
                plots++;
            }
        }
        long done = states.stream().filter("done"::equals).count();
        return new BatchMerge.Merged("sweep: " + done + " of " + ids.size() + " runs in " + dir.resolve(CSV) + ", "
                + plots + " plots in " + dir.resolve("plots"), leftOut);
    }

    static String fileName(String s) {
        return s.replaceAll("[^A-Za-z0-9_.-]", "_");
    }
}
