package org.wormsim.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.base.ConfigException;
import org.wormsim.io.ModelConfigs;

class ProprioceptionConfigTest {
    private static String fieldOf(String... sets) {
        return assertThrows(ConfigException.class, () -> ModelConfigs.loader().load(null, List.of(sets))).field();
    }

    @Test
    void defaultsBindWithTheCpgAsController() {
        WormConfig c = ModelConfigs.defaults();
        assertEquals(ControllerKind.CPG, c.controller().kind());
        assertEquals(ControllerKind.PROPRIOCEPTIVE,
                ModelConfigs.loader().load(null, List.of("controller.kind=proprioceptive")).controller().kind());
    }

    /** Out of range, or a field larger than the 24-joint body: the error names the key. */
    @ParameterizedTest
    @CsvSource({"headThresholdRad, 0", "bodyThresholdRad, -0.1", "muscleTimeConstantMs, 0", "receptiveJoints, 0",
        "headAdaptationMs, 0.5", "headAdaptationMs, -1", "headJoints, 24", "headSensedJoints, 25", "receptiveJoints, 24"})
    void badParameterNamesItsField(String key, String value) {
        String field = "controller.proprioceptive." + key;
        assertEquals(field, fieldOf(field + "=" + value));
    }

    @Test
    void unknownControllerKindNamesItsField() {
        assertEquals("controller.kind", fieldOf("controller.kind=clockwork"));
    }
}
