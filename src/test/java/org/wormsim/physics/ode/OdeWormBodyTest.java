package org.wormsim.physics.ode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.ode4j.ode.DMass;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Segment;
import org.wormsim.model.WormConfig;

/** The built bodies follow docs/MODEL.md §1 (Table 1, masses, initial pose) and the snapshot is in µm. */
class OdeWormBodyTest {
    private final WormConfig config = OdeReference.config();
    private final Body body = config.body();

    @Test
    void segmentMassesSumToBodyMass() {
        try (OdeWormBody w = new OdeWormBody(body, 9.81)) {
            double sum = 0;
            for (int i = 0; i < w.segmentCount(); i++) {
                double m = w.bodies[i].getMass().getMass() * OdeUnits.MASS_KG;
                assertEquals(body.segmentMassKg(i), m, 1e-12 * body.massKg());
                sum += m;
            }
            assertEquals(5e-9, sum, 1e-20);
            assertEquals(2.81e-11, w.bodies[1].getMass().getMass() * OdeUnits.MASS_KG, 0.005e-11);
            assertEquals(3.15e-10, w.bodies[11].getMass().getMass() * OdeUnits.MASS_KG, 0.005e-10);
        }
    }

    @Test
    void boxesHaveTable1DimensionsAndBoxInertia() {
        try (OdeWormBody w = new OdeWormBody(body, 9.81)) {
            assertEquals(25, w.segmentCount());
            for (int i = 0; i < 25; i++) {
                Segment s = body.segment(i);
                double l = OdeUnits.length(s.lengthUm());
                double d = OdeUnits.length(2 * s.radiusUm());
                assertEquals(l / 2, w.halfLength[i], 1e-12);
                assertEquals(d / 2, w.radius[i], 1e-12);
                DMass m = (DMass) w.bodies[i].getMass();
                double mass = m.getMass();
                assertEquals(mass * (d * d + d * d) / 12, m.getI().get(0, 0), 1e-12 * mass);
                assertEquals(mass * (l * l + d * d) / 12, m.getI().get(1, 1), 1e-12 * mass);
                assertEquals(mass * (l * l + d * d) / 12, m.getI().get(2, 2), 1e-12 * mass);
            }
            assertEquals(OdeUnits.length(50), 2 * w.halfLength[0], 1e-12);
            assertEquals(OdeUnits.length(24), w.radius[0], 1e-12);
            assertEquals(OdeUnits.length(100), 2 * w.halfLength[24], 1e-12);
        }
    }

    @Test
    void wormStartsStraightAlongXHeadForwardResting() {
        try (OdeWorm w = new OdeWorm(config)) {
            BodyState s = w.snapshot();
            assertEquals(0, s.timeS());
            assertEquals(26, s.segmentCount() + 1);
            // head tip at +L/2, each joint at L/2 − its distance from the head tip, tail tip at −L/2
            assertEquals(500, s.point(0, 0), 1e-9);
            assertEquals(24, s.point(0, 2), 1e-9);
            for (int k = 0; k < 24; k++) {
                assertEquals(500 - body.jointPositionUm(k), s.point(k + 1, 0), 1e-9);
                assertEquals(0, s.point(k + 1, 1), 1e-9);
                assertEquals(0, s.dvAngle(k), 1e-12);
                assertEquals(0, s.lrAngle(k), 1e-12);
            }
            assertEquals(-500, s.point(25, 0), 1e-9);
            double sumX = 0;
            for (int i = 0; i < 25; i++) {
                Segment g = body.segment(i);
                assertEquals(g.radiusUm(), s.pose(i, 2), 1e-9, "segment rests on z = 0");
                // body x (head → tail) is world −x: a half turn about z
                assertEquals(0, s.pose(i, 3), 1e-12);
                assertEquals(1, Math.abs(s.pose(i, 6)), 1e-12);
                sumX += s.pose(i, 0) * g.lengthUm();
            }
            assertEquals(0, sumX / 1000, 1e-9, "centred at the origin");
        }
    }
}
