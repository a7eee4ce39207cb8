package org.wormsim.physics.planar;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.ResistiveForceDrag;

/** The planar worm feels the resistive-force drag of its velocity in a fluid ({@link ResistiveForceDrag}), in water and at 1000 mPa·s. */
class PlanarFluidDragTest {
    @ParameterizedTest(name = "{0} mPa·s, {1}")
    @CsvSource({"1, along", "1, across", "1000, across"})
    void aStraightWormFeelsTheResistiveForceDragOfItsVelocity(double eta, String direction) {
        boolean across = direction.equals("across");
        double v0 = ResistiveForceDrag.V0_M_PER_S;
        WormConfig c = ResistiveForceDrag.fluid("planar", eta);
        try (PlanarWorm w = new PlanarWorm(c)) {
            w.setRigidVelocity(across ? 0 : v0, across ? v0 : 0);
            ResistiveForceDrag.assertDragOfOneStep("planar", c, w, eta, across);
        }
    }
}
