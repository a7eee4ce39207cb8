package org.wormsim.render;

import com.jme3.app.Application;
import org.wormsim.features.Posture;
import org.wormsim.model.BodyState;
import org.wormsim.sim.RecentGait;
import org.wormsim.sim.Simulation;
import org.wormsim.skeleton.Spine;

/**
 * Drives a simulation from the render loop in the windowed mode: wall time goes to a
 * {@link PlaybackClock}, the simulation takes whole fixed steps toward its target (within a wall
 * budget per frame), and the scene then mirrors the latest snapshot. Render-frame tpf never becomes
 * a physics step. The HUD's gait figures come from a {@link RecentGait}: the last
 * {@value #GAIT_WINDOW_S} simulated seconds sampled at {@value #GAIT_FPS} frames per simulated
 * second, re-measured every {@value #GAIT_REFRESH_S} simulated s.
 */
final class SimulationState extends BareAppState {
    /** Wall time the physics may take per rendered frame, ns. */
    private static final long BUDGET_NS = 40_000_000L;
    /** Span of simulated time the HUD's gait figures describe, s. */
    static final double GAIT_WINDOW_S = 10;
    /** Skeleton frames per simulated second measured for the HUD. */
    static final double GAIT_FPS = 25;
    /** Least simulated time between two measurements of the HUD's gait figures, s. */
    static final double GAIT_REFRESH_S = 0.5;

    private final Simulation sim;
    private final PlaybackClock clock;
    private final WormScene scene;
    private final RecentGait gait = new RecentGait(GAIT_WINDOW_S, GAIT_FPS, GAIT_REFRESH_S);
    private BodyState latest;
    private RuntimeException failure;

    SimulationState(Simulation sim, WormScene scene) {
        this.sim = sim;
        this.scene = scene;
        this.clock = new PlaybackClock(sim.stepS(), 0.25);
    }

    PlaybackClock clock() {
        return clock;
    }

    /** The gait of the last {@value #GAIT_WINDOW_S} simulated seconds. */
    RecentGait gait() {
        return gait;
    }

    /** Centroid of the worm in the scene's snapshot, µm (x, y): the feature extractor's centroid. */
    double[] centroidUm() {
        return centroidUm(latest);
    }

    /** Centroid of the skeleton of {@code s}, µm (x, y), as {@link Posture} defines it. */
    static double[] centroidUm(BodyState s) {
        Posture p = Posture.of(Spine.of(s.planarPointsUm()));
        return new double[] {p.cx(), p.cy()};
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
        gait.offer(latest);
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
                if (gait.due(sim.timeS())) {
                    gait.offer(sim.state());
                }
            }
        } catch (RuntimeException e) {
            failure = e;
        }
        if (sim.steps() != before) {
            latest = sim.state();
            scene.mirror(latest);
        }
    }
}
