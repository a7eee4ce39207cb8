package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/** The fidelity experiments' options of {@link OdeOptions}: defaults, validation, and a resting worm. */
class OdeOptionsTest {
    @Test
    void defaultsKeepRigidContactsOnTheBottomFace() {
        OdeOptions d = OdeOptions.defaults();
        assertEquals(0, d.frictionHeight());
        assertEquals(0, d.contactStiffness());
    }

    @Test
    void rejectsOutOfRangeValues() {
        OdeOptions d = OdeOptions.defaults();
        assertThrows(IllegalArgumentException.class, () -> d.withFrictionHeight(1.5));
        assertThrows(IllegalArgumentException.class, () -> d.withFrictionHeight(-0.1));
        assertThrows(IllegalArgumentException.class, () -> d.withCompliantContacts(0.01, 0));
        assertThrows(IllegalArgumentException.class, () -> d.withCompliantContacts(-1, 1e-4));
    }

    /** Raised contact points leave the normal rows unchanged: the relaxed worm still rests at z = r. */
    @Test
    void relaxedWormRestsOnRaisedContacts() {
        WormConfig c = OdeReference.config();
        try (OdeWorm w = new OdeWorm(c, OdeOptions.defaults().withFrictionHeight(1))) {
            for (int s = 0; s < 40; s++) {
                w.step(MuscleActivations.relaxed(c.body().jointCount()));
            }
            BodyState b = w.snapshot();
            for (int i = 0; i < c.body().segmentCount(); i++) {
                double r = c.body().segment(i).radiusUm();
                assertEquals(r, b.pose(i, 2), 0.01, "S" + (i + 1) + " height");
            }
        }
    }
}
