package org.wormsim.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.ControllerKind;
import org.wormsim.model.Engine;
import org.wormsim.model.MediumChoice;
import org.wormsim.model.WormConfig;
import picocli.CommandLine.Option;

/**
 * The model options every command that builds a worm shares: the embedded defaults
 * ({@code resources/model.json}), then {@code --preset}, then {@code --engine} (its engine, step and
 * control interval), then {@code --config}, then {@code --medium} and {@code --controller} as typed
 * overrides, then each {@code --set}.
 */
final class ModelOptions {
    @Option(names = "--preset", paramLabel = "NAME",
            description = "Start from a shipped preset: paper (the original model: Coulomb friction), n2-agar "
                    + "(the paper's worm fitted to real N2 worms) or swim-crawl (a ten times more resistive agar film, "
                    + "twice the muscle force and the proprioceptive controller: one worm that swims and crawls) or n2 "
                    + "(the proprioceptive worm with Hill's force-velocity law and an adapting head, fitted at once to "
                    + "Fang-Yen's curve across viscosities and to S1's crawl on agar).")
    private String preset;

    @Option(names = "--engine", paramLabel = "ENGINE",
            description = "planar (default: fast, in the agar plane) or ode (full 3D on ode4j: lifting, rolling), "
                    + "each with its measured step; --set numerics.stepMs=... still overrides it.")
    private Engine engine;

    @Option(names = "--medium", paramLabel = "MEDIUM",
            description = "agar (default: on the agar plane), water (swimming in water, 1 mPa·s) or fluid:ETA "
                    + "(swimming in a fluid of viscosity ETA mPa·s).")
    private String medium;

    @Option(names = "--controller", paramLabel = "KIND",
            description = "cpg (default: the clock-driven pattern generator) or proprioceptive (the rhythm from "
                    + "the body's own bending); sets controller.kind.")
    private ControllerKind controller;

    @Option(names = "--config", paramLabel = "FILE", description = "JSON file overriding any subset of the model.")
    private Path config;

    @Option(names = "--set", paramLabel = "KEY=VALUE", description = "Override one value, e.g. cpg.intervalMs=120 (repeatable).")
    private List<String> sets = new ArrayList<>();

    WormConfig load() {
        return ModelConfigs.loader().bind(tree());
    }

    /**
     * The {@code @fit} block of the model file ({@code --config}) when it has one, else of the
     * preset: the fit the base model came from; null when neither was fitted.
     */
    JsonNode baseFit() {
        JsonNode f = config == null ? null : ModelConfigs.loader().fileTree(config).get("@fit");
        return f != null || preset == null ? f : ModelConfigs.loader().presetTree(preset).get("@fit");
    }

    /** The merged model tree before binding (a fit's or a sweep's base). */
    ObjectNode tree() {
        ModelConfigs.Loader loader = ModelConfigs.loader();
        ObjectNode t = loader.tree(preset, engine, config, List.of());
        if (medium != null || controller != null) {
            WormConfig c = loader.bind(t);
            if (medium != null) {
                c = c.withEnvironment(medium().applyTo(c.environment()));
            }
            if (controller != null) {
                c = c.withController(c.controller().withKind(controller));
            }
            t = Json.mapper().valueToTree(c);
        }
        return loader.tree(List.of(t), null, sets);
    }

    private MediumChoice medium() {
        try {
            return MediumChoice.parse(medium);
        } catch (IllegalArgumentException e) {
            throw new InputException("--medium " + medium + ": " + e.getMessage());
        }
    }

    /**
     * These options with {@code name} as the preset when the user gave none (an experiment on the
     * paper's claims starts from the paper's model).
     */
    ModelOptions withDefaultPreset(String name) {
        if (preset == null) {
            preset = name;
        }
        return this;
    }

    /** The options as given, for provenance. */
    String describe() {
        List<String> given = new ArrayList<>();
        if (preset != null) {
            given.add("--preset " + preset);
        }
        if (engine != null) {
            given.add("--engine " + engine.userName());
        }
        if (config != null) {
            given.add("--config " + config);
        }
        if (medium != null) {
            given.add("--medium " + medium);
        }
        if (controller != null) {
            given.add("--controller " + controller.name().toLowerCase(Locale.ROOT));
        }
        for (String s : sets) {
            given.add("--set " + s);
        }
        return given.isEmpty() ? "defaults" : String.join(" ", given);
    }
}
