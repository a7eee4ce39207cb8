package org.wormsim.batch;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.base.Version;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/**
 * A sweep turned into a batch plan: one model config per point of the design (the base model
 * with the point's values set), each validated before anything runs, and one {@code simulate}
 * item per run writing {@code runs/run-NNNN/}. The folder gets {@code sweep.json} (the spec, the
 * base model and every run's values, with the program version) and the runs' configs under
 * {@code batch/configs/}.
 */
public final class Sweep {
    /** Folder of the run folders inside a sweep folder. */
    public static final String RUNS = "runs";
    static final String FILE = "sweep.json";

    private Sweep() {
    }

    /** The run ids of {@code n} runs: {@code run-0000}, … (at least four digits). */
    static String runId(int i, int n) {
        return String.format("run-%0" + Math.max(4, String.valueOf(n - 1).length()) + "d", i);
    }

    /**
     * The plan of {@code spec} over {@code base} (a merged model tree) into {@code dir}, every run's
     * config validated; {@code baseDescription} says how the base was given. Writes nothing.
     */
    public static Planned plan(Path specFile, SweepSpec spec, ObjectNode base, String baseDescription, Path dir)
            throws IOException {
        List<String> keys = spec.keys();
        for (String k : keys) {
            try {
                if (!ConfigLoader.get(base, k).isNumber()) {
                    throw new InputException(specFile + ": parameters." + k + ": not a numeric model key");
                }
            } catch (ConfigException e) {
                throw new InputException(specFile + ": parameters." + k + ": not a model key");
            }
        }
        checkAxes(specFile, spec, base);
        List<double[]> points = spec.points();
        Path abs = dir.toAbsolutePath().normalize();
        List<BatchPlan.PlanItem> items = new ArrayList<>();
        List<ObjectNode> configs = new ArrayList<>();
        ObjectNode sweep = Json.mapper().createObjectNode();
        sweep.put("program", "wormsim");
        sweep.put("version", Version.get());
        sweep.put("spec", specFile.toString());
        sweep.put("base", baseDescription);
        sweep.put("design", spec.design().token());
        sweep.put("seconds", spec.seconds());
        sweep.put("fps", spec.fps());
        if (spec.design() != SweepDesign.GRID) {
            sweep.put("samples", spec.samples());
            sweep.put("seed", spec.seed());
        }
        ArrayNode ks = sweep.putArray("keys");
        keys.forEach(ks::add);
        ArrayNode runs = sweep.putArray("runs");
        for (int i = 0; i < points.size(); i++) {
            String id = runId(i, points.size());
            ObjectNode tree = base.deepCopy();
            ObjectNode row = runs.addObject();
            row.put("run", id);
            for (int j = 0; j < keys.size(); j++) {
                ConfigLoader.set(tree, keys.get(j), DoubleNode.valueOf(points.get(i)[j]));
                row.put(keys.get(j), points.get(i)[j]);
            }
            WormConfig config;
            try {
                config = ModelConfigs.loader().bind(tree);
            } catch (ConfigException e) {
                throw new InputException(specFile + ": " + id + " (" + row + "): " + e.getMessage());
            }
            double maxFps = 1.0 / config.numerics().stepS();
            if (spec.fps() > maxFps) {
                throw new InputException(specFile + ": fps: must be > 0 and <= " + maxFps + " (one frame per physics"
                        + " step of " + id + "), got " + spec.fps());
            }
            configs.add(tree);
            Path configFile = abs.resolve(BatchPlan.FOLDER).resolve("configs").resolve(id + ".json");
            String output = RUNS + "/" + id;
            items.add(new BatchPlan.PlanItem(id, List.of("simulate", "--config", configFile.toString(),
                    "--seconds", Double.toString(spec.seconds()), "--fps", Double.toString(spec.fps()), "--quiet",
                    "--force", "--out", CommandItem.staging(abs, output).toString()), output));
        }
        sweep.set("baseModel", base);
        return new Planned(new BatchPlan("sweep", Version.get(), items), configs, sweep);
    }

    /**
     * Each axis value (a grid's values, a range's ends) set alone into {@code base} and bound by the
     * model loader, so a value out of the key's bounds is named with its key before anything runs.
     */
    private static void checkAxes(Path specFile, SweepSpec spec, ObjectNode base) {
        for (String k : spec.keys()) {
            List<Double> vs = spec.design() == SweepDesign.GRID ? spec.values().get(k)
                    : List.of(spec.ranges().get(k)[0], spec.ranges().get(k)[1]);
            for (double v : vs) {
                ObjectNode tree = base.deepCopy();
                ConfigLoader.set(tree, k, DoubleNode.valueOf(v));
                try {
                    ModelConfigs.loader().bind(tree);
                } catch (ConfigException e) {
                    throw new InputException(specFile + ": parameters." + k + ": " + v + " is out of bounds: "
                            + e.getMessage());
                }
            }
        }
    }

    /**
     * A sweep's plan with the inputs its items read, written by {@link #writeInputs} once the
     * folder is accepted; {@code replace} (a forced sweep) first removes the runs and configs of
     * the folder's earlier sweep.
     */
    public record Planned(BatchPlan plan, List<ObjectNode> configs, ObjectNode sweepJson) {
        public void writeInputs(Path dir, boolean replace) throws IOException {
            Path abs = dir.toAbsolutePath().normalize();
            if (replace) {
                AtomicFile.deleteTree(abs.resolve(RUNS));
                AtomicFile.deleteTree(abs.resolve(BatchPlan.FOLDER).resolve("configs"));
            }
            for (int i = 0; i < plan.items().size(); i++) {
                AtomicFile.writeJson(abs.resolve(BatchPlan.FOLDER).resolve("configs")
                        .resolve(plan.items().get(i).id() + ".json"), configs.get(i));
            }
            AtomicFile.writeJson(abs.resolve(FILE), sweepJson);
        }
    }
}
