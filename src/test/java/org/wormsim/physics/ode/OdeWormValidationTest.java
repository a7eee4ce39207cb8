package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.SimulationFailure;

/** The per-step validation reports when and where the state went wrong. */
class OdeWormValidationTest {
    private final WormConfig config = OdeReference.config();

    @Test
    void jointGapBeyondTheLimitFailsNamingTheJoint() {
        // an absurdly tight limit makes round-off in the first step a "gap"
        try (OdeWorm w = new OdeWorm(config, OdeOptions.defaults().withGapFraction(1e-15))) {
            SimulationFailure f = assertThrows(SimulationFailure.class, () -> w.step(MuscleActivations.relaxed(24)));
            assertTrue(f.getMessage().matches("simulation failed at t = [0-9.]+ s: joint J\\d+ pulled apart by .* µm \\(limit .* µm\\)"),
                    f.getMessage());
            assertEquals(config.numerics().stepS(), f.timeS(), 1e-12, "fails at the end of the first step");
        }
    }

    @Test
    void relaxedWormPassesValidation() {
        try (OdeWorm w = new OdeWorm(config)) {
            for (int i = 0; i < 20; i++) {
                w.step(MuscleActivations.relaxed(24));
            }
            assertTrue(w.worstGapFraction() < 1e-3, "gap " + w.worstGapFraction());
        }
    }

    @Test
    void wrongActivationCountIsRejected() {
        try (OdeWorm w = new OdeWorm(config)) {
            assertThrows(IllegalArgumentException.class, () -> w.step(MuscleActivations.relaxed(23)));
        }
    }
}
