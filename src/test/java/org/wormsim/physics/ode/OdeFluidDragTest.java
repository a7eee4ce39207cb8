package org.wormsim.physics.ode;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.ResistiveForceDrag;

/** The 3D worm feels the resistive-force drag of its velocity in a fluid ({@link ResistiveForceDrag}), in water and at 1000 mPa·s. */
class OdeFluidDragTest {
    @ParameterizedTest(name = "{0} mPa·s, {1}")
    @CsvSource({"1, along", "1, across", "1000, along"})
    void aStraightWormFeelsTheResistiveForceDragOfItsVelocity(double eta, String direction) {
        boolean across = direction.equals("across");
        double v0 = OdeUnits.velocity(ResistiveForceDrag.V0_M_PER_S);
        WormConfig c = ResistiveForceDrag.fluid("ode", eta);
        try (OdeWorm w = new OdeWorm(c)) {
            for (int i = 0; i < c.body().segmentCount(); i++) {
                w.body(i).setLinearVel(across ? 0 : v0, across ? v0 : 0, 0);
            }
            ResistiveForceDrag.assertDragOfOneStep("ode", c, w, eta, across);
        }
    }
}
