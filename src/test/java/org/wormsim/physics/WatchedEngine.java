package org.wormsim.physics;

import java.util.function.Consumer;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;

/**
 * An engine whose steps and end a test or probe can watch: delegates everything to {@code engine},
 * calls {@code afterStep} after each step (e.g. to sum contact counts) and hands the final state to
 * {@code atClose} before closing it (the body after a {@code MeasuredRun}).
 *
 * @param <E> the engine's type, so that {@code afterStep} can read what only it offers
 */
public record WatchedEngine<E extends WormPhysics>(E engine, Consumer<E> afterStep, Consumer<BodyState> atClose)
        implements WormPhysics {
    @Override
    public void step(MuscleActivations activations) {
        engine.step(activations);
        afterStep.accept(engine);
    }

    @Override
    public void stepPosed(double[] bendsRad) {
        engine.stepPosed(bendsRad);
        afterStep.accept(engine);
    }

    @Override
    public void place(org.wormsim.model.LyingPose pose) {
        engine.place(pose);
    }

    @Override
    public double timeS() {
        return engine.timeS();
    }

    @Override
    public BodyState snapshot() {
        return engine.snapshot();
    }

    @Override
    public void close() {
        atClose.accept(engine.snapshot());
        engine.close();
    }
}
