package org.wormsim.render;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import org.wormsim.model.BodyState;
import org.wormsim.sim.Simulation;

/**
 * Drives a simulation from the render loop in the windowed mode: wall time goes to a
 * {@link PlaybackClock}, the simulation takes whole fixed steps toward its target (within a wall
 * budget per frame), and the scene then mirrors the latest snapshot. Render-frame tpf never becomes
 * a physics step.
 */
final class SimulationState extends BaseAppState {
    /** Wall time the physics may take per rendered frame, ns. */
    private static final long BUDGET_NS = 40_000_000L;

    private final Simulation sim;
    private final PlaybackClock clock;
    private final WormScene scene;
    private final MotionStats stats;
    private BodyState latest;
    private RuntimeException failure;

    SimulationState(Simulation sim, WormScene scene, int statsJoint) {
        this.sim = sim;
        this.scene = scene;
        this.clock = new PlaybackClock(sim.stepS(), 0.25);
        this.stats = new MotionStats(2.0, statsJoint);
    }

    PlaybackClock clock() {
        return clock;
    }

    MotionStats stats() {
        return stats;
    }

    /** Simulated time of the scene's snapshot, s. */
    double timeS() {
        return sim.timeS();
    }

    long steps() {
        return sim.steps();
    }

    /** The error that stopped the physics, or null. */
    RuntimeException failure() {
        return failure;
    }

    BodyState latest() {
        return latest;
    }

    @Override
    protected void initialize(Application app) {
        latest = sim.state();
        scene.mirror(latest);
        stats.add(latest);
    }

    @Override
    public void update(float tpf) {
        if (failure != null) {
            return;
        }
        long targetSteps = Math.round(clock.target(tpf, sim.timeS()) / sim.stepS());
        long start = System.nanoTime();
        long before = sim.steps();
        try {
            while (sim.steps() < targetSteps && System.nanoTime() - start < BUDGET_NS) {
                sim.step();
            }
        } catch (RuntimeException e) {
            failure = e;
        }
        if (sim.steps() != before) {
            latest = sim.state();
            scene.mirror(latest);
            stats.add(latest);
        }
    }

    @Override
    protected void cleanup(Application app) {
    }

    @Override
    protected void onEnable() {
    }

    @Override
    protected void onDisable() {
    }
}
