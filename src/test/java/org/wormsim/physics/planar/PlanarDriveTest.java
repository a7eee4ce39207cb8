package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.JointTorqueModel;

/** The planar engine's muscle drive, with and without the force–velocity law. */
class PlanarDriveTest {
    private static MuscleActivations both(double ventral, double dorsal) {
        double[] a = new double[24 * 4];
        for (int k = 0; k < 24; k++) {
            for (Muscle m : Muscle.values()) {
                a[4 * k + m.ordinal()] = m.ventral() ? ventral : dorsal;
            }
        }
        return MuscleActivations.of(a);
    }

    @Test
    void withHillsLawTheLinearisedTorqueIsTheExactOneAtTheStepsStartRateWithItsSlope() {
        JointTorqueModel m = new JointTorqueModel(ModelConfigs.loader().load(null, null, List.of(
                "muscles.forceVelocity.law=HILL", "muscles.forceVelocity.maxShorteningRadPerS=5")).muscles());
        PlanarDrive d = new PlanarDrive(m, 24);
        d.set(both(0.8, 0.3));
        double theta = 0.25;
        double f = m.cellForce(theta);
        for (double w : new double[] {-4, -0.5, 0.7, 3}) {
            double linear = d.drive(3, w) * f - d.damping(3, theta, w) * w;
            assertEquals(exact(m, 0.8, 0.3, f, w), linear, 1e-9 * f, "at ω = " + w);
            double h = 1e-6;
            double slope = (exact(m, 0.8, 0.3, f, w + h) - exact(m, 0.8, 0.3, f, w - h)) / (2 * h);
            assertEquals(-slope, d.damping(3, theta, w), 1e-6 * f, "damping is −∂M/∂ω at ω = " + w);
        }
    }

    /** M = c F [A_V g(c ω) − A_D g(−c ω)], each side's two cells summed. */
    private static double exact(JointTorqueModel m, double ventral, double dorsal, double f, double w) {
        double c = Math.cos(Math.toRadians(30));
        return c * f * (2 * ventral * m.forceVelocityFactor(c * w) - 2 * dorsal * m.forceVelocityFactor(-c * w));
    }

    @Test
    void withoutALawTheDriveIsTheMuscleUnitAndAddsNoDamping() {
        JointTorqueModel m = new JointTorqueModel(ModelConfigs.defaults().muscles());
        PlanarDrive d = new PlanarDrive(m, 24);
        MuscleActivations a = both(0.8, 0.3);
        d.set(a);
        assertEquals(m.muscleUnit(a, 7).dv(), d.drive(7, 2.5), 0);
        assertEquals(0, d.damping(7, 0.3, 2.5), 0);
        assertThrows(IllegalArgumentException.class, () -> d.set(MuscleActivations.relaxed(23)));
    }
}
