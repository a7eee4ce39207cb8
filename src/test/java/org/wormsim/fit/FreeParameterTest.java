package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.wormsim.base.InputException;

class FreeParameterTest {
    @Test
    void linearScaleMapsTheUnitIntervalOntoTheBounds() {
        FreeParameter p = FreeParameter.parse("cpg.intervalMs=80:200");
        assertEquals(80, p.value(0));
        assertEquals(200, p.value(1));
        assertEquals(140, p.value(0.5));
        assertEquals(0.5, p.unit(140), 1e-12);
        assertEquals(80, p.value(-3), "clamped below");
    }

    @Test
    void logScaleMapsTheMidpointToTheGeometricMean() {
        FreeParameter p = FreeParameter.parse("environment.friction.lateral=1:16:log");
        assertEquals(4, p.value(0.5), 1e-12);
        assertEquals(0.75, p.unit(8), 1e-12);
    }

    @Test
    void valuesAreRoundedToFourSignificantDigitsOrToIntegers() {
        assertEquals(123.5, FreeParameter.parse("a=100:200").value(0.2345678));
        assertEquals(3.142e-12, FreeParameter.parse("a=1e-12:1e-11").value((3.14159e-12 - 1e-12) / 9e-12), 1e-27);
        assertEquals(17, FreeParameter.parse("cpg.wavelengthJoints=12:32:int").value(0.26));
    }

    @Test
    void badSpecificationsAreOneLineInputErrors() {
        for (String bad : new String[] {"cpg.intervalMs", "cpg.intervalMs=200:80", "cpg.intervalMs=5:5", "x=a:b",
            "x=1:2:cubic", "x=-1:2:log", "=1:2"}) {
            InputException e = assertThrows(InputException.class, () -> FreeParameter.parse(bad), bad);
            assertTrue(e.getMessage().startsWith("--free ") && !e.getMessage().contains("\n"), e.getMessage());
        }
    }
}
