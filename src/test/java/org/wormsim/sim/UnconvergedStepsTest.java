package org.wormsim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.WormPhysics;
import org.wormsim.physics.planar.PlanarWorm;

/**
 * A run counts the steps its engine had to redo, remembers when the first was, and is judged
 * unconverged when more than {@link Recording#MAX_UNCONVERGED_FRACTION} of its steps needed it.
 */
class UnconvergedStepsTest {
    private static final WormConfig CONFIG = ModelConfigs.defaults();

    /** The planar worm, reporting one redone step in every {@code every} steps after {@code fromS}. */
    private static final class Redoing implements WormPhysics {
        private final PlanarWorm worm = new PlanarWorm(CONFIG);
        private final double fromS;
        private final int every;
        private long steps;
        private long redone;

        Redoing(double fromS, int every) {
            this.fromS = fromS;
            this.every = every;
        }

        @Override
        public void stepPosed(double[] bendsRad) {
            throw new UnsupportedOperationException("this test engine takes activations only");
        }

        @Override
        public void place(org.wormsim.model.LyingPose pose) {
            throw new UnsupportedOperationException("this test engine starts straight");
        }

        @Override
        public void step(MuscleActivations a) {
            worm.step(a);
            steps++;
            if (worm.timeS() > fromS && steps % every == 0) {
                redone++;
            }
        }

        @Override
        public double timeS() {
            return worm.timeS();
        }

        @Override
        public BodyState snapshot() {
            return worm.snapshot();
        }

        @Override
        public long unconvergedSteps() {
            return redone;
        }

        @Override
        public void close() {
            worm.close();
        }
    }

    private static Recording run(Redoing physics) {
        try (Simulation sim = new Simulation(physics, new CpgController(CONFIG.cpg()), CONFIG.numerics())) {
            return new SkeletonRecorder(2, 10).run(sim, f -> { });
        }
    }

    @Test
    void aFewRedoneStepsAreCountedWithTheTimeOfTheFirstButTheRunStaysConverged() {
        // 800 steps of 2.5 ms; one redone step in 200 after 1 s: 2 steps, the first at step 600 (1.5 s)
        Recording r = run(new Redoing(1, 200));
        assertEquals(800, r.physicsSteps());
        assertEquals(2, r.unconvergedSteps());
        assertEquals(1.5, r.firstUnconvergedTimeS(), 1e-9);
        assertFalse(r.tooManyUnconverged(), "0.25 % of the steps");
    }

    @Test
    void moreThanOneStepInAHundredRedoneMakesTheRunUnconverged() {
        // one in 50 after 0: 16 of 800 = 2 %
        Recording r = run(new Redoing(0, 50));
        assertEquals(16, r.unconvergedSteps());
        assertEquals(50 * CONFIG.numerics().stepS(), r.firstUnconvergedTimeS(), 1e-9);
        assertTrue(r.tooManyUnconverged());
    }

    @Test
    void aRunWithoutRedoneStepsHasNoFirstTime() {
        Recording r = run(new Redoing(100, 1));
        assertEquals(0, r.unconvergedSteps());
        assertTrue(Double.isNaN(r.firstUnconvergedTimeS()));
    }
}
