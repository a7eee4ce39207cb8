package org.wormsim.model;

import org.wormsim.base.ConfigException;

/**
 * How the physics is integrated (docs/MODEL.md §5).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param engine formulation
 * @param stepMs fixed physics step, ms
 * @param controlIntervalMs interval at which the controller recomputes activations, ms; a whole
 *     multiple of {@code stepMs}
 */
public record Numerics(Engine engine, double stepMs, double controlIntervalMs) {
    public Numerics {
        Check.present("engine", engine);
        Check.range("stepMs", stepMs, 1e-3, 50, "above 50 ms a CPG tick is resolved by fewer than 3 steps");
        Check.range("controlIntervalMs", controlIntervalMs, stepMs, 1000, "at least one physics step, at most a second");
        double ratio = controlIntervalMs / stepMs;
        if (Math.abs(ratio - Math.rint(ratio)) > 1e-9 || Math.rint(ratio) < 1) {
            throw new ConfigException("controlIntervalMs", "must be a whole multiple of numerics.stepMs (" + stepMs
                    + " ms), got " + controlIntervalMs + " ms; set the two together");
        }
    }

    public double stepS() {
        return stepMs / 1000.0;
    }

    /** Physics steps per control update, ≥ 1. */
    public int stepsPerControl() {
        return (int) Math.rint(controlIntervalMs / stepMs);
    }
}
