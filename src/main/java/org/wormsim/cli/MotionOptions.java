package org.wormsim.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.features.Measurement;
import org.wormsim.features.MotionThresholds;
import picocli.CommandLine.Option;

/**
 * The motion-state options shared by {@code features} and {@code compare}: the thresholds
 * ({@code --state-set key=value}, keys of {@link MotionThresholds}) and whether clip features are
 * measured over the whole clip or over its forward stretches only ({@code --motion forward}).
 */
final class MotionOptions {
    @Option(names = "--motion", paramLabel = "all|forward", defaultValue = "all",
            description = "Measure clip features over the whole clip (all, the default) or its forward stretches only.")
    private String motion;

    @Option(names = "--min-seconds", paramLabel = "S", defaultValue = "3",
            description = "With --motion forward: shortest forward stretch used, s (default ${DEFAULT-VALUE}).")
    private double minSeconds;

    @Option(names = "--state-set", paramLabel = "KEY=VALUE",
            description = "A motion-state threshold, e.g. moveBodyLengthsPerS=0.05 (docs/FEATURES.md; repeatable).")
    private List<String> sets = new ArrayList<>();

    /** The thresholds: the documented defaults with every {@code --state-set} applied. */
    private MotionThresholds thresholds() {
        ObjectNode tree = Json.mapper().valueToTree(MotionThresholds.DEFAULT);
        for (String s : sets) {
            int eq = s.indexOf('=');
            if (eq <= 0) {
                throw new InputException("--state-set " + s + ": expected key=value");
            }
            JsonNode v;
            try {
                v = Json.mapper().readTree(s.substring(eq + 1).trim());
            } catch (JsonProcessingException e) {
                throw new InputException("--state-set " + s + ": the value must be a number");
            }
            try {
                ConfigLoader.set(tree, s.substring(0, eq).trim(), v);
            } catch (ConfigException e) {
                throw new InputException("--state-set " + s + ": " + e.getMessage());
            }
        }
        try {
            return Json.mapper().treeToValue(tree, MotionThresholds.class);
        } catch (JsonProcessingException e) {
            Throwable c = e.getCause();
            throw new InputException("--state-set: " + (c instanceof ConfigException ce ? ce.getMessage() : e.getOriginalMessage()));
        }
    }

    /** How clip features are measured, as the options say; an error names the option. */
    Measurement measurement() {
        if (!motion.equals("all") && !motion.equals("forward")) {
            throw new InputException("--motion " + motion + ": expected all or forward");
        }
        if (!(minSeconds > 0)) {
            throw new InputException("--min-seconds: must be > 0, got " + minSeconds);
        }
        return new Measurement(thresholds(), motion.equals("forward"), minSeconds);
    }
}
