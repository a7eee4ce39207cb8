package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;

/**
 * The items of a batch folder as command lines, {@code DIR/batch/plan.json}: what local runs,
 * SLURM array tasks, {@code wormsim jobs} and {@code --resume} all read. Item {@code i} is SLURM
 * array index {@code i}.
 *
 * @param command the wormsim command that made the batch (sweep, analyze, fit): how its outputs are merged
 * @param version the program version that wrote the plan
 * @param items the items, in their order in the merged outputs
 */
public record BatchPlan(String command, String version, List<PlanItem> items) {
    /** Folder of the plan, the item ledger and the logs inside a batch folder. */
    public static final String FOLDER = "batch";
    static final String FILE = "plan.json";

    /**
     * One item: its id, the command line that makes it, and optionally (empty: none) the folder,
     * relative to the batch folder, that the command writes under a hidden temporary name and that
     * is renamed into place when it succeeded.
     */
    public record PlanItem(String id, List<String> args, String output) {
        /** {@code name} as an item id (letters, digits, {@code ._-}), made unique among {@code taken}, which gets it. */
        public static String id(String name, Set<String> taken) {
            String base = name.replaceAll("[^A-Za-z0-9._-]", "_").replaceAll("^\\.+", "_");
            String id = base.isEmpty() ? "item" : base;
            for (int k = 2; !taken.add(id); k++) {
                id = base + "-" + k;
            }
            return id;
        }

        public PlanItem {
            args = List.copyOf(args);
            output = output == null ? "" : output;
            if (!id.matches("[A-Za-z0-9._-]+") || id.startsWith(".")) {
                throw new IllegalArgumentException("item id not a safe file name: " + id);
            }
        }
    }

    public BatchPlan {
        items = List.copyOf(items);
        Set<String> ids = new HashSet<>();
        for (PlanItem i : items) {
            if (!ids.add(i.id())) {
                throw new IllegalArgumentException("duplicate item id " + i.id());
            }
        }
    }

    public static Path file(Path dir) {
        return dir.resolve(FOLDER).resolve(FILE);
    }

    public static boolean exists(Path dir) {
        return Files.isRegularFile(file(dir));
    }

    public void write(Path dir) throws IOException {
        AtomicFile.writeJson(file(dir), this);
    }

    /** Reads the plan of a batch folder; a folder without one is a user error naming it. */
    public static BatchPlan read(Path dir) {
        Path f = file(dir);
        if (!Files.isRegularFile(f)) {
            throw new InputException(dir + ": not a batch folder (no " + FOLDER + "/" + FILE + ")");
        }
        try {
            return Json.mapper().readValue(f.toFile(), BatchPlan.class);
        } catch (IOException e) {
            throw new InputException(f + ": unreadable batch plan: " + e.getMessage());
        }
    }

    /** True when {@code other} runs the same items with the same command lines. */
    public boolean sameItems(BatchPlan other) {
        JsonNode a = Json.mapper().valueToTree(items);
        JsonNode b = Json.mapper().valueToTree(other.items);
        return command.equals(other.command) && a.equals(b);
    }
}
