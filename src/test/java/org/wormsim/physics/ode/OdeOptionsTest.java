package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/** {@link OdeOptions}: validation, and a relaxed worm resting at its boxes' height on either agar law. */
class OdeOptionsTest {
    @Test
    void rejectsOutOfRangeValues() {
        OdeOptions d = OdeOptions.defaults();
        assertThrows(IllegalArgumentException.class, () -> d.withContactSoftness(0, 1e-5));
        assertThrows(IllegalArgumentException.class, () -> d.withContactSoftness(1.5, 1e-5));
        assertThrows(IllegalArgumentException.class, () -> d.withContactSoftness(0.2, -1));
        assertThrows(IllegalArgumentException.class, () -> d.withGapFraction(0));
        assertThrows(IllegalArgumentException.class, () -> d.withStiffnessFloor(0));
    }

    @Test
    void relaxedWormRestsOnTheAgarUnderEitherLaw() {
        for (AgarLaw law : AgarLaw.values()) {
            WormConfig c = OdeReference.config();
            c = c.withEnvironment(c.environment().withLaw(law));
            try (OdeWorm w = new OdeWorm(c)) {
                for (int s = 0; s < 40; s++) {
                    w.step(MuscleActivations.relaxed(c.body().jointCount()));
                }
                BodyState b = w.snapshot();
                for (int i = 0; i < c.body().segmentCount(); i++) {
                    double r = c.body().segment(i).radiusUm();
                    assertEquals(r, b.pose(i, 2), 0.01, law + ": S" + (i + 1) + " height");
                }
            }
        }
    }
}
