package org.wormsim.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ConfigLoader;

class ProprioceptionConfigTest {
    private static String fieldOf(String... sets) {
        return assertThrows(ConfigException.class, () -> ConfigLoader.model().load(null, List.of(sets))).field();
    }

    @Test
    void defaultsBindWithTheCpgAsController() {
        WormConfig c = ConfigLoader.model().defaults();
        assertEquals(ControllerKind.CPG, c.controller().kind());
        assertEquals(ControllerKind.PROPRIOCEPTIVE,
                ConfigLoader.model().load(null, List.of("controller.kind=proprioceptive")).controller().kind());
    }

    @Test
    void outOfRangeParametersNameTheirField() {
        String p = "controller.proprioceptive.";
        assertEquals(p + "headThresholdRad", fieldOf(p + "headThresholdRad=0"));
        assertEquals(p + "bodyThresholdRad", fieldOf(p + "bodyThresholdRad=-0.1"));
        assertEquals(p + "muscleTimeConstantMs", fieldOf(p + "muscleTimeConstantMs=0"));
        assertEquals(p + "receptiveJoints", fieldOf(p + "receptiveJoints=0"));
        assertEquals("controller.kind", fieldOf("controller.kind=clockwork"));
    }

    @Test
    void fieldsLargerThanTheBodyAreRefused() {
        String p = "controller.proprioceptive.";
        assertEquals(p + "headJoints", fieldOf(p + "headJoints=24"));
        assertEquals(p + "headSensedJoints", fieldOf(p + "headSensedJoints=25"));
        assertEquals(p + "receptiveJoints", fieldOf(p + "receptiveJoints=24"));
    }
}
