package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The objective's profile terms, joint by joint and in groups of consecutive joints. */
class ObjectiveTest {
    /** A clip target with a four-joint bend profile of 1 rad ± 0.1 rad at every joint. */
    private static Target bends(double... values) {
        double[] scales = new double[values.length];
        java.util.Arrays.fill(scales, 0.1);
        return new Target("clip", "test", Map.of(Feature.BEND, new Goal(values, scales, "test")), Map.of(), null, null, null);
    }

    private static double score(int jointsPerGroup, Target t, double... measured) {
        Objective o = new Objective(Map.of(Feature.BEND, 1.0), jointsPerGroup);
        return o.score(List.of(t), List.of(Map.of(Feature.BEND, measured))).value();
    }

    @Test
    void jointByJointEveryJointsErrorCounts() {
        // z = (1.2 - 1) / 0.1 = 2 at joint 1, 0 elsewhere: mean z² = 4 / 4
        assertEquals(1.0, score(1, bends(1, 1, 1, 1), 1.2, 1, 1, 1), 1e-12);
    }

    @Test
    void inGroupsAGroupIsComparedAsTheSumOfItsJointsWithTheSumOfTheirScales() {
        // groups of 2: (2.2 - 2) / 0.2 = 1 and 0, mean z² = 1 / 2
        assertEquals(0.5, score(2, bends(1, 1, 1, 1), 1.2, 1, 1, 1), 1e-12);
        // errors of opposite sign within a group cancel
        assertEquals(0.0, score(2, bends(1, 1, 1, 1), 1.2, 0.8, 1, 1), 1e-12);
        assertEquals(2.0, score(1, bends(1, 1, 1, 1), 1.2, 0.8, 1, 1), 1e-12);
    }

    @Test
    void theLastGroupMayBeShorter() {
        // five joints in groups of 2: {1,2}, {3,4}, {5}; only joint 5 is off, by z = 3 in its own group
        assertEquals(3.0, score(2, bends(1, 1, 1, 1, 1), 1, 1, 1, 1, 1.3), 1e-12);
    }

    @Test
    void aProfileOfAnotherLengthIsMissingInGroupsToo() {
        assertEquals(Objective.MISSING, score(2, bends(1, 1, 1, 1), 1, 1, 1), 0);
        assertEquals(Objective.MISSING, score(1, bends(1, 1, 1, 1), 1, 1, 1), 0);
    }

    @Test
    void fewerThanOneJointPerGroupIsRejected() {
        assertThrows(IllegalArgumentException.class, () -> new Objective(Map.of(Feature.BEND, 1.0), 0));
    }
}
