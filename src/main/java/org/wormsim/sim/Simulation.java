package org.wormsim.sim;

import org.wormsim.control.BendTrack;
import org.wormsim.control.Controller;
import org.wormsim.model.BodyState;
import org.wormsim.model.LyingPose;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.physics.WormPhysics;

/**
 * The fixed-step loop: the physics advances in steps of {@code numerics.stepMs}; the controller is
 * asked for new activations every {@code numerics.controlIntervalMs} (a whole number of steps) and
 * they are held in between. Time is always a whole number of steps, never a render frame's tpf.
 * A replay ({@link #replaying}) has no controller: each step drives the joints to the measured
 * bends at its end ({@link WormPhysics#stepPosed}), the muscles relaxed.
 */
public final class Simulation implements AutoCloseable {
    private final WormPhysics physics;
    private final Controller controller;
    private final BendTrack track;
    private final int stepsPerControl;
    private final double stepS;
    private long steps;
    private MuscleActivations activations;
    private double firstRedoS = Double.NaN;

    public Simulation(WormPhysics physics, Controller controller, Numerics numerics) {
        this(physics, controller, null, numerics);
    }

    private Simulation(WormPhysics physics, Controller controller, BendTrack track, Numerics numerics) {
        this.physics = physics;
        this.controller = controller;
        this.track = track;
        this.stepsPerControl = numerics.stepsPerControl();
        this.stepS = numerics.stepS();
    }

    /**
     * A replay of {@code track}: the body is laid in {@code start} and each step drives its joints
     * along the track, the medium deciding where it goes.
     */
    public static Simulation replaying(WormPhysics physics, BendTrack track, LyingPose start, Numerics numerics) {
        physics.place(start);
        return new Simulation(physics, null, track, numerics);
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
        long redone = physics.unconvergedSteps();
        if (track != null) {
            if (activations == null) {
                activations = MuscleActivations.relaxed(track.frame(0).length);
            }
            physics.stepPosed(track.bendsAt(timeS() + stepS));
        } else {
            if (steps % stepsPerControl == 0) {
                activations = controller.update(timeS(), controller.readsBody() ? physics.snapshot() : null);
            }
            physics.step(activations);
        }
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
