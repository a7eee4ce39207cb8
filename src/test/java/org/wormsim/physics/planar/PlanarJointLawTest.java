package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.physics.JointTorqueModel;

class PlanarJointLawTest {
    private final JointTorqueModel model = new JointTorqueModel(ModelConfigs.defaults().muscles());
    private final PlanarJointLaw law = new PlanarJointLaw(model);

    @Test
    void torqueEqualsTheDvComponentOfTheSpecTorqueModelForSymmetricActivations() {
        Random rnd = new Random(7);
        for (int i = 0; i < 2000; i++) {
            double a = rnd.nextDouble();
            boolean ventral = rnd.nextBoolean();
            double[] v = new double[4];
            for (Muscle m : Muscle.values()) {
                v[m.ordinal()] = m.ventral() == ventral ? a : 0;
            }
            MuscleActivations act = MuscleActivations.of(v);
            double theta = (rnd.nextDouble() - 0.5) * (i % 2 == 0 ? 1.2 : 0.04);
            double u = model.muscleUnit(act, 0).dv();
            double expected = model.elastic(act, 0, theta, 0).dv();
            assertEquals(expected, law.torque(theta, u), 1e-24 + 1e-12 * Math.abs(expected));
            assertEquals(law.torque(theta, u), law.torqueOnPiece(theta, u, law.piece(theta)), 1e-24);
        }
    }

    @Test
    void stiffnessIsMinusTheSlopeOfTheTorqueOnEachPiece() {
        double u = 1.3;
        double eps = model.params().pressureSmoothingRad();
        for (double theta : new double[] {-0.5, -eps / 2, eps / 3, 0.4}) {
            double d = 1e-6 * eps;
            double fd = -(law.torque(theta + d, u) - law.torque(theta - d, u)) / (2 * d);
            assertEquals(fd, law.stiffness(theta, u), 1e-6 * Math.abs(fd));
        }
    }

    /** Paper constants: k ≥ 0.8 k_s − 2 cos 30° |s| = 8 − 5.12 &gt; 0 (10⁻¹² N·m/rad) on every piece. */
    @Test
    void jointEnergyIsConvexForEveryAdmissibleDriveWithThePaperConstants() {
        double maxDrive = 2 * Math.cos(Math.toRadians(model.params().muscleAngleDeg()));
        for (int piece = 0; piece <= law.breakpointCount(); piece++) {
            assertEquals(true, law.stiffnessOnPiece(maxDrive, piece) > 0);
            assertEquals(true, law.stiffnessOnPiece(-maxDrive, piece) > 0);
        }
        double s = 0.5 * 10e-12 - 2.5e-12 / (Math.PI / 10);
        assertEquals(0.8 * 10e-12 + maxDrive * s, law.minStiffness(maxDrive), 1e-24);
    }

    /** Beyond θ₀ = F_max/|s| (0.845 rad for the paper) a cell pulls with zero force, never pushes. */
    @Test
    void beyondTheZeroForceBendOnlyCuticleAndPressureAct() {
        double theta0 = 2.5e-12 / (2.5e-12 / (Math.PI / 10) - 0.5 * 10e-12);
        assertEquals(theta0, model.zeroForceBendRad(), 1e-12);
        double u = 1.5;
        for (double theta : new double[] {-2.0, -theta0 - 1e-9, theta0 + 1e-9, 1.3}) {
            double restoring = -0.8 * 10e-12 * theta - model.params().pressureNm() * Math.signum(theta);
            assertEquals(restoring, law.torque(theta, u), 1e-24);
            assertEquals(law.torque(theta, u), law.torqueOnPiece(theta, u, law.piece(theta)), 1e-24);
            assertEquals(0.8 * 10e-12, law.stiffness(theta, u), 1e-24);
        }
        assertEquals(0, model.cellForce(1.0));
    }

    /** One backward-Euler step with b' of b θ' = −k θ decays exactly by e^{−hk/b}. */
    @Test
    void fittedDampingMakesOneImplicitStepOfARelaxingJointExact() {
        double b = model.params().dampingNmsPerRad();
        double k = 8e-12;
        for (double h : new double[] {1e-4, 2.5e-3, 1e-2, 5e-2}) {
            double bf = law.fittedDamping(h, k);
            double factor = bf / (bf + h * k);
            assertEquals(Math.exp(-h * k / b), factor, 1e-12);
        }
    }
}
