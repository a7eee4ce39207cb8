package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The exponentially fitted damping makes one backward-Euler step exact for first-order relaxation. */
class JointDriveTest {
    @Test
    void fittedDampingReproducesExponentialRelaxation() {
        double b = 20;
        for (double hk : new double[] {1e-6, 0.1, 4, 10, 40, 200}) {
            double bf = JointDrive.fittedDamping(hk, b);
            // backward Euler with spring k and damper b' multiplies the distance to equilibrium by b'/(b' + hk)
            assertEquals(Math.exp(-hk / b), bf / (bf + hk), 1e-12, "hk = " + hk);
        }
    }

    @Test
    void fittedDampingTendsToPlainDampingForSmallSteps() {
        assertEquals(20, JointDrive.fittedDamping(1e-9, 20), 1e-8);
        assertEquals(20 - 0.05, JointDrive.fittedDamping(0.1, 20), 1e-4);
    }
}
