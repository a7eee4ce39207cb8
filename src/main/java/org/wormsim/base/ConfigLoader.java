package org.wormsim.base;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.exc.InvalidFormatException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.exc.ValueInstantiationException;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.List;
import java.util.Map;

/**
 * Loads a settings record from the embedded defaults (a JSON resource), deep-merged with layers
 * (presets), an optional override file holding any subset of the keys, then {@code key=value}
 * overrides on dotted paths ({@code cpg.intervalMs=120}, {@code cpg.weights[3]=0.5}). The result is
 * bound with the strict mapper ({@link Json}); every failure becomes a {@link ConfigException}
 * naming the field. The model's loader adds presets and engines ({@code io.ModelConfigs}).
 */
public class ConfigLoader<T> {
    private final Class<T> type;
    private final String resource;

    /**
     * @param type the record the settings bind to
     * @param resource the class-path resource of the embedded defaults, e.g. {@code /model.json}
     */
    public ConfigLoader(Class<T> type, String resource) {
        this.type = type;
        this.resource = resource;
    }

    /** The embedded defaults. */
    public T defaults() {
        return load(null, List.of());
    }

    /** Defaults, then {@code overrideFile} (null for none), then {@code sets}, bound. */
    public T load(Path overrideFile, List<String> sets) {
        return bind(tree(List.of(), overrideFile, sets), overrideFile, sets);
    }

    /**
     * Binds {@code tree}, as {@link #bind(JsonNode)}; a value refused there that came from
     * {@code overrideFile} (and no set replaced it) is refused naming the file.
     */
    public T bind(JsonNode tree, Path overrideFile, List<String> sets) {
        try {
            return bind(tree);
        } catch (ConfigException e) {
            if (overrideFile != null && fromFile(e.field(), overrideFile, sets)) {
                throw e.in(overrideFile);
            }
            throw e;
        }
    }

    /** Whether {@code field}, or a group holding it, is in {@code file} and no set names it. */
    private static boolean fromFile(String field, Path file, List<String> sets) {
        for (String s : sets) {
            String key = s.substring(0, Math.max(0, s.indexOf('='))).trim();
            if (!key.isEmpty() && (field.equals(key) || field.startsWith(key + ".") || field.startsWith(key + "["))) {
                return false;
            }
        }
        JsonNode tree = readFile(file);
        for (String f = field; !f.isEmpty(); f = f.replaceFirst("(^|\\.)[^.\\[]*$|\\[\\d+\\]$", "")) {
            try {
                get(tree, f);
                return true;
            } catch (UserException notThere) {
                // the file may hold a group that holds the field: try the field's parent
            }
        }
        return false;
    }

    /**
     * The merged tree before binding: the embedded defaults, deep-merged with each of
     * {@code layers} in turn (e.g. a preset), then with {@code overrideFile} (null for none), then
     * with each {@code key=value} of {@code sets}. Top-level keys beginning with {@code @} in a
     * layer or override file are provenance (what produced the file) and are skipped.
     */
    public ObjectNode tree(List<JsonNode> layers, Path overrideFile, List<String> sets) {
        ObjectNode tree = defaultsTree();
        for (JsonNode layer : layers) {
            merge(tree, layer, "");
        }
        if (overrideFile != null) {
            try {
                merge(tree, readFile(overrideFile), "");
            } catch (ConfigException e) {
                throw e.in(overrideFile);
            }
        }
        for (String s : sets) {
            applySet(tree, s);
        }
        return tree;
    }

    /** A JSON resource of the build (a preset, an engine's numerics); {@code what} names it in errors. */
    protected static JsonNode resourceTree(String resource, String what) {
        try (InputStream in = ConfigLoader.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException(what + " missing from the build");
            }
            return Json.mapper().readTree(in);
        } catch (IOException e) {
            throw new IllegalStateException(what + " unreadable", e);
        }
    }

    /** One segment of a dotted key: a field name and, for {@code name[i]}, an array index (else −1). */
    private record Segment(String name, int index) {
        static Segment[] of(String key) {
            String[] parts = key.split("\\.", -1);
            for (String part : parts) {
                if (part.isBlank()) {
                    throw new ConfigException("'" + key + "'", "not a key (an empty name before, between or after dots)");
                }
            }
            Segment[] out = new Segment[parts.length];
            for (int i = 0; i < parts.length; i++) {
                String part = parts[i];
                int idx = -1;
                int br = part.indexOf('[');
                if (br >= 0 && part.endsWith("]")) {
                    try {
                        idx = Integer.parseInt(part.substring(br + 1, part.length() - 1));
                    } catch (NumberFormatException e) {
                        idx = -1;
                    }
                    if (idx < 0) {
                        throw new ConfigException(key, "bad index (a whole number from 0)");
                    }
                    part = part.substring(0, br);
                }
                out[i] = new Segment(part, idx);
            }
            return out;
        }
    }

    /** The node at dotted path {@code key} ({@code cpg.intervalMs}, {@code cpg.weights[3]}) of {@code tree}. */
    public static JsonNode get(JsonNode tree, String key) {
        JsonNode node = tree;
        for (Segment seg : Segment.of(key)) {
            node = node == null ? null : node.get(seg.name());
            if (node != null && seg.index() >= 0) {
                node = node.isArray() && seg.index() < node.size() ? node.get(seg.index()) : null;
            }
            if (node == null) {
                throw new ConfigException(key, "unknown key");
            }
        }
        return node;
    }

    /** Sets dotted path {@code key} of {@code tree} to {@code value} (the key must exist). */
    public static void set(ObjectNode tree, String key, JsonNode value) {
        Segment[] segs = Segment.of(key);
        JsonNode node = tree;
        for (int i = 0; i < segs.length; i++) {
            String part = segs[i].name();
            int idx = segs[i].index();
            JsonNode child = node.get(part);
            if (!(node instanceof ObjectNode obj) || child == null) {
                throw new ConfigException(key, "unknown key");
            }
            boolean last = i == segs.length - 1;
            if (idx >= 0) {
                if (!(child instanceof ArrayNode arr) || idx >= arr.size()) {
                    throw new ConfigException(key, "index out of range");
                }
                if (last) {
                    arr.set(idx, value);
                    return;
                }
                node = arr.get(idx);
            } else if (last) {
                if (child.isContainerNode() && !value.isContainerNode()) {
                    throw new ConfigException(key, "is a group of settings, not a single value");
                }
                obj.set(part, value);
                return;
            } else {
                node = child;
            }
        }
    }

    /** Binds a complete tree (e.g. a resolved config written by an earlier run). */
    public T bind(JsonNode tree) {
        try {
            return Json.mapper().treeToValue(tree, type);
        } catch (ValueInstantiationException e) {
            Throwable c = e.getCause();
            String path = path(e);
            if (c instanceof ConfigException ce) {
                throw path.isEmpty() ? ce : ce.within(path);
            }
            throw new ConfigException(path.isEmpty() ? "config" : path, String.valueOf(c == null ? e.getOriginalMessage() : c.getMessage()));
        } catch (InvalidFormatException e) {
            String p = path(e);
            Class<?> target = e.getTargetType();
            if (target != null && target.isEnum()) {
                List<String> names = new java.util.ArrayList<>();
                for (Object c : target.getEnumConstants()) {
                    names.add(((Enum<?>) c).name().toLowerCase(java.util.Locale.ROOT));
                }
                throw new ConfigException(p.isEmpty() ? "config" : p, "must be one of " + String.join(", ", names)
                        + " (in any case), got '" + e.getValue() + "'");
            }
            throw new ConfigException(p.isEmpty() ? "config" : p, firstLine(e.getOriginalMessage()));
        } catch (UnrecognizedPropertyException e) {
            String p = path(e);
            throw new ConfigException(p, "unknown key (known: " + e.getKnownPropertyIds() + ")");
        } catch (JsonMappingException e) {
            String p = path(e);
            String msg = e.getOriginalMessage();
            if (msg.startsWith("Missing required creator property") || msg.startsWith("Missing creator property")
                    || msg.contains("Null value for creator property") || msg.startsWith("Cannot map `null`")) {
                msg = "is missing";
            } else {
                msg = firstLine(msg);
            }
            throw new ConfigException(p.isEmpty() ? "config" : p, msg);
        } catch (JsonProcessingException e) {
            throw new ConfigException("config", firstLine(e.getOriginalMessage()));
        }
    }

    /** The defaults as a mutable JSON tree. */
    public ObjectNode defaultsTree() {
        try (InputStream in = ConfigLoader.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("embedded defaults " + resource + " missing from the build");
            }
            return (ObjectNode) Json.mapper().readTree(in);
        } catch (IOException e) {
            throw new IllegalStateException("embedded defaults " + resource + " unreadable", e);
        }
    }

    /** The JSON object of an override file as written, provenance included; one line naming the file when it is not one. */
    public JsonNode fileTree(Path file) {
        return readFile(file);
    }

    private static JsonNode readFile(Path file) {
        JsonNode n = Json.readFile(file);
        if (n == null || !n.isObject()) {
            throw new InputException(file + ": expected a JSON object");
        }
        return n;
    }

    private static void merge(ObjectNode base, JsonNode over, String prefix) {
        Iterator<Map.Entry<String, JsonNode>> it = over.fields();
        while (it.hasNext()) {
            Map.Entry<String, JsonNode> e = it.next();
            if (prefix.isEmpty() && e.getKey().startsWith("@")) {
                continue;
            }
            String key = prefix + e.getKey();
            JsonNode existing = base.get(e.getKey());
            if (existing == null) {
                throw new ConfigException(key, "unknown key");
            }
            if (existing.isObject() && e.getValue().isObject()) {
                merge((ObjectNode) existing, e.getValue(), key + ".");
            } else {
                base.set(e.getKey(), e.getValue());
            }
        }
    }

    private static void applySet(ObjectNode tree, String assignment) {
        int eq = assignment.indexOf('=');
        if (eq <= 0) {
            throw new InputException("--set " + assignment + ": expected key=value");
        }
        String key = assignment.substring(0, eq).trim();
        String raw = assignment.substring(eq + 1).trim();
        JsonNode value;
        try {
            value = Json.mapper().readTree(raw);
        } catch (JsonProcessingException e) {
            value = null;
        }
        if (value == null || value.isMissingNode()) {
            value = Json.mapper().getNodeFactory().textNode(raw);
        }
        set(tree, key, value);
    }

    private static String path(JsonMappingException e) {
        StringBuilder b = new StringBuilder();
        for (JsonMappingException.Reference r : e.getPath()) {
            if (r.getFieldName() != null) {
                if (b.length() > 0) {
                    b.append('.');
                }
                b.append(r.getFieldName());
            } else if (r.getIndex() >= 0) {
                b.append('[').append(r.getIndex()).append(']');
            }
        }
        return b.toString();
    }

    private static String firstLine(String s) {
        if (s == null) {
            return "invalid";
        }
        int nl = s.indexOf('\n');
        return nl < 0 ? s : s.substring(0, nl);
    }
}
