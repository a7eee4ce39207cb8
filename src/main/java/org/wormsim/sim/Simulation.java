package org.wormsim.sim;

import org.wormsim.control.Controller;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.physics.WormPhysics;

/**
 * The fixed-step loop: the physics advances in steps of {@code numerics.stepMs}; the controller is
 * asked for new activations every {@code numerics.controlIntervalMs} (a whole number of steps) and
 * they are held in between. Time is always a whole number of steps, never a render frame's tpf.
 */
public final class Simulation implements AutoCloseable {
    private final WormPhysics physics;
    private final Controller controller;
    private final int stepsPerControl;
    private final double stepS;
    private long steps;
    private MuscleActivations activations;
    private double firstRedoS = Double.NaN;

    public Simulation(WormPhysics physics, Controller controller, Numerics numerics) {
        this.physics = physics;
        this.controller = controller;
        this.stepsPerControl = numerics.stepsPerControl();
        this.stepS = numerics.stepS();
    }

    /** Solver sub-steps per physics step ({@link WormPhysics#subStepsPerStep()}). */
    public int subStepsPerStep() {
        return physics.subStepsPerStep();
    }

    /** Simulated time, s: steps taken × step. */
    public double timeS() {
        return steps * stepS;
    }

    public long steps() {
        return steps;
    }

    /** Step solves the engine had to redo ({@link WormPhysics#unconvergedSteps()}). */
    public long unconvergedSteps() {
        return physics.unconvergedSteps();
    }

    /** Time at the end of the first step the engine had to redo, s; NaN if none. */
    public double firstUnconvergedTimeS() {
        return firstRedoS;
    }

    public double stepS() {
        return stepS;
    }

    /** The current state. */
    public BodyState state() {
        return physics.snapshot();
    }

    /** The activations in force over the last step (null before the first step). */
    public MuscleActivations activations() {
        return activations;
    }

    /** One physics step, asking the controller first when a control update is due. */
    public void step() {
        if (steps % stepsPerControl == 0) {
            activations = controller.update(timeS(), physics.snapshot());
        }
        long redone = physics.unconvergedSteps();
        physics.step(activations);
        steps++;
        if (Double.isNaN(firstRedoS) && physics.unconvergedSteps() > redone) {
            firstRedoS = timeS();
        }
    }

    /** Steps until the time reaches {@code timeS} (to within half a step). */
    public void advanceTo(double timeS) {
        long target = Math.round(timeS / stepS);
        while (steps < target) {
            step();
        }
    }

    @Override
    public void close() {
        physics.close();
    }
}
