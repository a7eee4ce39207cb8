package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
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
 * array index {@code i}. Paths inside the batch folder are stored relative to it and resolved
 * against the folder the plan is read from, so a copied folder resumes and collects.
 *
 * @param command the wormsim command that made the batch (sweep, analyze, fit): how its outputs are merged
 * @param version the program version that wrote the plan
 * @param items the items, in their order in the merged outputs
 */
public record BatchPlan(String command, String version, List<PlanItem> items) {
    /** Folder of the plan, the item ledger and the logs inside a batch folder. */
    public static final String FOLDER = "batch";
    static final String FILE = "plan.json";
    private static final String FOLDER_ARGS = "folderArgs";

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

    /**
     * Writes the plan into {@code dir}; an argument that is a path inside {@code dir} is stored
     * relative to it, its index listed in the item's {@code folderArgs}, so a copied folder still runs.
     */
    public void write(Path dir) throws IOException {
        Path base = dir.toAbsolutePath().normalize();
        ObjectNode tree = Json.mapper().valueToTree(this);
        for (JsonNode item : tree.path("items")) {
            ArrayNode args = (ArrayNode) item.get("args");
            ArrayNode inFolder = Json.mapper().createArrayNode();
            for (int i = 0; i < args.size(); i++) {
                Path p = insideOrNull(base, args.get(i).asText());
                if (p != null) {
                    args.set(i, TextNode.valueOf(p.toString().isEmpty() ? "." : p.toString()));
                    inFolder.add(i);
                }
            }
            if (!inFolder.isEmpty()) {
                ((ObjectNode) item).set(FOLDER_ARGS, inFolder);
            }
        }
        AtomicFile.writeJson(file(dir), tree);
    }

    /**
     * {@code arg} relative to {@code base} when it is a normalized absolute path inside it (one that
     * reads back as the same string), else null.
     */
    private static Path insideOrNull(Path base, String arg) {
        try {
            Path p = Path.of(arg);
            return p.isAbsolute() && p.toString().equals(arg) && p.equals(p.normalize()) && p.startsWith(base)
                    ? base.relativize(p) : null;
        } catch (InvalidPathException e) {
            return null;
        }
    }

    /** The item's {@code folderArgs} resolved against {@code base} (absolute paths of plans written before stay). */
    private static void resolveFolderArgs(JsonNode tree, Path base, Path f) {
        for (JsonNode item : tree.path("items")) {
            JsonNode inFolder = item.isObject() ? ((ObjectNode) item).remove(FOLDER_ARGS) : null;
            if (inFolder == null) {
                continue;
            }
            JsonNode args = item.get("args");
            for (JsonNode i : inFolder) {
                if (args == null || !args.isArray() || !i.canConvertToInt() || i.asInt() < 0 || i.asInt() >= args.size()) {
                    throw new InputException(f + ": unreadable batch plan: " + FOLDER_ARGS + " " + i + " is not an argument");
                }
                ((ArrayNode) args).set(i.asInt(), TextNode.valueOf(base.resolve(args.get(i.asInt()).asText()).normalize()
                        .toString()));
            }
        }
    }

    /** Reads the plan of a batch folder; a folder without one is a user error naming it. */
    public static BatchPlan read(Path dir) {
        Path f = file(dir);
        if (!Files.isRegularFile(f)) {
            throw new InputException(dir + ": not a batch folder (no " + FOLDER + "/" + FILE + ")");
        }
        try {
            JsonNode tree = Json.mapper().readTree(f.toFile());
            resolveFolderArgs(tree, dir.toAbsolutePath().normalize(), f);
            return Json.mapper().treeToValue(tree, BatchPlan.class);
        } catch (IOException | IllegalArgumentException e) {
            throw new InputException(f + ": unreadable batch plan: " + org.wormsim.base.IoProblem.reason(e));
        }
    }

    /** True when {@code other} runs the same items with the same command lines. */
    public boolean sameItems(BatchPlan other) {
        JsonNode a = Json.mapper().valueToTree(items);
        JsonNode b = Json.mapper().valueToTree(other.items);
        return command.equals(other.command) && a.equals(b);
    }
}
