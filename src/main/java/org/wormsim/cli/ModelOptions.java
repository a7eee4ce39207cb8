package org.wormsim.cli;

import org.wormsim.io.ModelConfigs;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import picocli.CommandLine.Option;

/**
 * The model options every command that builds a worm shares: the embedded defaults
 * ({@code resources/model.json}), then {@code --preset}, then {@code --engine} (its engine, step and
 * control interval), then {@code --config}, then {@code --medium} and {@code --controller}, then each
 * {@code --set}.
 */
final class ModelOptions {
    /** The engines a user picks by name; each brings its measured numerics ({@code resources/engines/}). */
    enum EngineChoice {
        planar, ode
    }

    /** The controllers a user picks by name (config key {@code controller.kind}). */
    enum ControllerName {
        cpg, proprioceptive
    }

    @Option(names = "--preset", paramLabel = "NAME",
            description = "Start from a shipped preset: paper (the original model: Coulomb friction), n2-agar "
                    + "(the paper's worm fitted to real N2 worms) or swim-crawl (a ten times more resistive agar film, "
                    + "twice the muscle force and the proprioceptive controller: one worm that swims and crawls).")
    private String preset;

    @Option(names = "--engine", paramLabel = "ENGINE",
            description = "planar (default: fast, in the agar plane) or ode (full 3D on ode4j: lifting, rolling), "
                    + "each with its measured step; --set numerics.stepMs=... still overrides it.")
    private EngineChoice engine;

    @Option(names = "--medium", paramLabel = "MEDIUM",
            description = "agar (default: on the agar plane), water (swimming in water, 1 mPa·s) or fluid:ETA "
                    + "(swimming in a fluid of viscosity ETA mPa·s).")
    private String medium;

    @Option(names = "--controller", paramLabel = "KIND",
            description = "cpg (default: the clock-driven pattern generator) or proprioceptive (the rhythm from "
                    + "the body's own bending); sets controller.kind.")
    private ControllerName controller;

    @Option(names = "--config", paramLabel = "FILE", description = "JSON file overriding any subset of the model.")
    private Path config;

    @Option(names = "--set", paramLabel = "KEY=VALUE", description = "Override one value, e.g. cpg.intervalMs=120 (repeatable).")
    private List<String> sets = new ArrayList<>();

    WormConfig load() {
        return ModelConfigs.loader().bind(tree());
    }

    /** The merged model tree before binding (a fit's base). */
    ObjectNode tree() {
        List<String> all = new ArrayList<>(mediumSets(medium));
        if (controller != null) {
            all.add("controller.kind=" + controller.name());
        }
        all.addAll(sets);
        return ModelConfigs.loader().tree(preset, engine == null ? null : engine.name(), config, all);
    }

    /** The model keys {@code --medium} stands for. */
    static List<String> mediumSets(String medium) {
        if (medium == null) {
            return List.of();
        }
        if (medium.equals("agar")) {
            return List.of("environment.medium=AGAR");
        }
        if (medium.equals("water")) {
            return List.of("environment.medium=FLUID", "environment.fluid.viscosityMPaS=1");
        }
        if (medium.startsWith("fluid:")) {
            String eta = medium.substring("fluid:".length());
            double v;
            try {
                v = Double.parseDouble(eta);
            } catch (NumberFormatException e) {
                v = Double.NaN;
            }
            if (!(v > 0) || Double.isInfinite(v)) {
                throw new InputException("--medium " + medium + ": the viscosity must be a number > 0 (mPa·s)");
            }
            return List.of("environment.medium=FLUID", "environment.fluid.viscosityMPaS=" + eta);
        }
        throw new InputException("--medium " + medium + ": expected agar, water or fluid:ETA (ETA in mPa·s)");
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

    /** Adds one {@code key=value} after the user's (e.g. an engine chosen by its own option). */
    void set(String assignment) {
        sets.add(assignment);
    }

    /** The options as given, for provenance. */
    String describe() {
        StringBuilder b = new StringBuilder();
        if (preset != null) {
            b.append("--preset ").append(preset);
        }
        if (engine != null) {
            b.append(b.length() > 0 ? " " : "").append("--engine ").append(engine);
        }
        if (config != null) {
            b.append(b.length() > 0 ? " " : "").append("--config ").append(config);
        }
        if (medium != null) {
            b.append(b.length() > 0 ? " " : "").append("--medium ").append(medium);
        }
        if (controller != null) {
            b.append(b.length() > 0 ? " " : "").append("--controller ").append(controller);
        }
        for (String s : sets) {
            b.append(b.length() > 0 ? " " : "").append("--set ").append(s);
        }
        return b.length() == 0 ? "defaults" : b.toString();
    }
}
