package org.wormsim.wcon;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** WCON unit strings against their SI values (factors from the SI prefix and unit definitions). */
class WconUnitsTest {
    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "s, 1", "ms, 1e-3", "millisecond, 1e-3", "seconds, 1", "min, 60", "minutes, 60", "h, 3600", "hour, 3600",
        "d, 86400", "us, 1e-6", "µs, 1e-6",
    })
    void timesConvertToSeconds(String unit, double seconds) {
        WconUnits.Unit u = WconUnits.parse(unit);
        assertTrue(u.isTime(), unit);
        assertEquals(seconds, u.toSi(1), seconds * 1e-12);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "m, 1", "mm, 1e-3", "um, 1e-6", "µm, 1e-6", "μm, 1e-6", "micron, 1e-6", "microns, 1e-6",
        "micrometre, 1e-6", "micrometers, 1e-6", "cm, 1e-2", "nm, 1e-9", "in, 0.0254", "inches, 0.0254",
        "km, 1e3", "millimetres, 1e-3",
    })
    void lengthsConvertToMetres(String unit, double metres) {
        WconUnits.Unit u = WconUnits.parse(unit);
        assertTrue(u.isLength(), unit);
        assertEquals(metres, u.toSi(1), metres * 1e-12);
    }

    @Test
    void anglesTemperaturesAndCompoundUnits() {
        assertEquals(Math.PI, WconUnits.parse("deg").toSi(180), 1e-15);
        assertEquals(1e-3, WconUnits.parse("mrad").toSi(1), 1e-18);
        assertEquals(Math.PI / 2, WconUnits.parse("degrees").toSi(90), 1e-15);
        assertEquals(293.15, WconUnits.parse("C").toSi(20), 1e-12);
        assertEquals(273.15, WconUnits.parse("F").toSi(32), 1e-12);
        assertEquals(1e-3, WconUnits.parse("mm/s").toSi(1), 1e-18);
        assertArrayEquals(new int[] {-1, 1, 0, 0, 0, 0}, WconUnits.parse("mm/s").dims());
        assertArrayEquals(new int[] {-1, 1, 0, 0, 0, 0}, WconUnits.parse("um*s^-1").dims());
        assertEquals(1e-12, WconUnits.parse("um^2").toSi(1), 1e-27);
        assertArrayEquals(WconUnits.parse("Hz").dims(), WconUnits.parse("1/s").dims());
        assertEquals(1e3, WconUnits.parse("kHz").toSi(1), 1e-9);
        assertEquals(0.5, WconUnits.parse("%").toSi(50), 1e-15);
        assertArrayEquals(new int[] {-2, 1, 0, 0, 0, 0}, WconUnits.parse("mm/(s*s)").dims());
        assertTrue(WconUnits.parse("px").isPixel());
        assertTrue(WconUnits.parse("pixels").isPixel());
    }

    /** The specification's abbreviations sec and r, the name centigrade, and scalar factors. */
    @Test
    void specificationAbbreviationsAndScalarFactors() {
        assertEquals(1, WconUnits.parse("sec").toSi(1), 0);
        assertEquals(1e-3, WconUnits.parse("msec").toSi(1), 1e-18);
        assertEquals(1, WconUnits.parse("r").toSi(1), 0);
        assertEquals(293.15, WconUnits.parse("centigrade").toSi(20), 1e-12);
        WconUnits.Unit frames = WconUnits.parse("0.04*s");
        assertTrue(frames.isTime());
        assertEquals(1.0, frames.toSi(25), 1e-15, "25 frames at 25 frames/s");
        assertEquals(7 * 86400, WconUnits.parse("7*day").toSi(1), 0, "a week");
        assertEquals(0.0254 / 72, WconUnits.parse("in/72").toSi(1), 1e-18, "a point");
        assertEquals(12 * 0.0254, WconUnits.parse("12*in").toSi(1), 1e-15, "a foot");
        assertEquals(2.5e-3, WconUnits.parse("2.5e-3 * m").toSi(1), 1e-18);
    }

    @Test
    void mixedPrefixFormsUnknownNamesAndOffsetsInCompoundsAreRefused() {
        for (String bad : new String[] {"msecond", "millis", "furlong", "mmin", "C/s", "mm/", "(mm", "mm^x", "S", "0*s",
            "-2*s"}) {
            assertThrows(IllegalArgumentException.class, () -> WconUnits.parse(bad), bad);
        }
    }
}
