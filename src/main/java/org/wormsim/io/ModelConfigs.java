package org.wormsim.io;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.InputException;
import org.wormsim.model.Engine;
import org.wormsim.model.WormConfig;

/**
 * Where a worm's parameters come from: the embedded defaults ({@code resources/model.json}), then a
 * shipped preset ({@code resources/presets/NAME.json}), then an engine's measured numerics
 * ({@code resources/engines/ENGINE.json}: engine, step and control interval), then a user's file,
 * then {@code key=value} overrides, bound strictly into a {@link WormConfig}.
 */
public final class ModelConfigs {
    /** Resource folder of the presets. */
    public static final String PRESETS = "/presets/";
    /** Resource folder of the engines' numerics. */
    public static final String ENGINES = "/engines/";
    private static final Loader LOADER = new Loader();

    private ModelConfigs() {
    }

    /** The model's loader. */
    public static Loader loader() {
        return LOADER;
    }

    /** The embedded default model. */
    public static WormConfig defaults() {
        return LOADER.defaults();
    }

    /** Names of the presets shipped in the jar (resource folder {@value #PRESETS}). */
    public static List<String> presets() {
        return List.of("paper", "n2-agar", "swim-crawl", "n2");
    }

    /** The loader of {@link WormConfig}, with presets and engines as layers between defaults and file. */
    public static final class Loader extends ConfigLoader<WormConfig> {
        private Loader() {
            super(WormConfig.class, "/model.json");
        }

        /** Defaults, then the named preset (null for none), then {@code overrideFile}, then {@code sets}, bound. */
        public WormConfig load(String preset, Path overrideFile, List<String> sets) {
            return bind(tree(preset, null, overrideFile, sets), overrideFile, sets);
        }

        /** As {@link #load(String, Path, List)} with {@code engine}'s numerics after the preset. */
        public WormConfig load(String preset, Engine engine, Path overrideFile, List<String> sets) {
            return bind(tree(preset, engine, overrideFile, sets), overrideFile, sets);
        }

        /** Shipped preset {@code preset} as written, its provenance ({@code @fit}) included. */
        public JsonNode presetTree(String preset) {
            if (!presets().contains(preset)) {
                throw new InputException("--preset " + preset + ": no such preset (known: " + String.join(", ", presets()) + ")");
            }
            return resourceTree(PRESETS + preset + ".json", "preset " + preset);
        }

        /**
         * The merged tree before binding: defaults, preset {@code preset} (null for none), engine
         * {@code engine}'s numerics (null for none; after the preset, so that a file or a set can
         * still change the step), {@code overrideFile} (null for none), each of {@code sets}.
         */
        public ObjectNode tree(String preset, Engine engine, Path overrideFile, List<String> sets) {
            List<JsonNode> layers = new ArrayList<>();
            if (preset != null) {
                if (!presets().contains(preset)) {
                    throw new InputException("--preset " + preset + ": no such preset (known: "
                            + String.join(", ", presets()) + ")");
                }
                layers.add(resourceTree(PRESETS + preset + ".json", "preset " + preset));
            }
            if (engine != null) {
                layers.add(resourceTree(ENGINES + engine.userName() + ".json", "engine " + engine.userName()));
            }
            return tree(layers, overrideFile, sets);
        }
    }
}
