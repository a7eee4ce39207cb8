package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;
import org.wormsim.physics.JointTorqueModel;

/**
 * The friction rows of one free box, through {@link PlanarStepSolver}: a box coasting on the agar
 * decelerates at μg (Coulomb, independent of speed) along its axis with μ_ax and across it with
 * μ_lat independently (ODE's friction pyramid), and stops dead instead of creeping.
 */
class PlanarFrictionTest {
    private static final double G = 9.81;
    private static final double MU_AX = 0.1;
    private static final double MU_LAT = 10;
    private static final double EPS = 1e-9;

    private static PlanarStepSolver box(double h, double vx, double vy) {
        PlanarJointLaw law = new PlanarJointLaw(new JointTorqueModel(ModelConfigs.defaults().muscles()));
        PlanarStepSolver s = new PlanarStepSolver(1, h, EPS, 50, law);
        double m = 1e-10;
        // axis along world x, centre at the reference point; 40 µm long, r = 20 µm
        s.setBody(0, 0, 0, 1, 0, 20e-6, 20e-6, m, m * (1600e-12 + 1600e-12) / 12, m * G / 4, MU_AX, MU_LAT);
        s.setPreviousTwist(0, 0, vx, vy);
        assertTrue(s.solve(0, vx, vy, new double[0]));
        return s;
    }

    @Test
    void slidingAlongTheAxisDeceleratesAtMuAxialTimesG() {
        double h = 1e-4;
        double v = 1e-3;
        PlanarStepSolver s = box(h, v, 0);
        assertEquals(v - MU_AX * G * h, s.twist(0, 1), 1e-15);
        assertEquals(0, s.twist(0, 2), 1e-15);
        assertEquals(0, s.twist(0, 0), 1e-12);
    }

    @Test
    void slidingAcrossDeceleratesAtMuLateralTimesG() {
        double h = 1e-6;
        double v = 1e-3;
        PlanarStepSolver s = box(h, 0, v);
        assertEquals(v - MU_LAT * G * h, s.twist(0, 2), 1e-15);
    }

    /** Oblique sliding: each direction brakes by its own μ (a box, not an ellipse). */
    @Test
    void obliqueSlidingBrakesEachDirectionIndependently() {
        double h = 1e-6;
        PlanarStepSolver s = box(h, 1e-3, 1e-3);
        assertEquals(1e-3 - MU_AX * G * h, s.twist(0, 1), 1e-15);
        assertEquals(1e-3 - MU_LAT * G * h, s.twist(0, 2), 1e-15);
    }

    @Test
    void slowBoxStopsWithinTheRoundingWidth() {
        double h = 1e-2;
        PlanarStepSolver s = box(h, 1e-4, 0);
        assertTrue(Math.abs(s.twist(0, 1)) <= EPS, "residual creep " + s.twist(0, 1));
        assertTrue(s.lastConverged());
    }
}
