package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.math.BigDecimal;
import org.junit.jupiter.api.Test;

class DecimalTest {
    @Test
    void roundsHalfAwayFromZero() {
        assertEquals("1.235", Decimal.format(1.2345, 3));
        assertEquals("-1.235", Decimal.format(-1.2345, 3));
        assertEquals("0.000", Decimal.format(-0.0001, 3));
    }

    /** A diverged run once wrote −9.2e15 µm as −9223372036854775.807: the long overflowed in rounding. */
    @Test
    void writesHugeValuesAsThemselvesInsteadOfOverflowing() {
        for (double v : new double[] {-3.7351895e13, 9.3e15, -1e20, 2.4793404541451564e178, Double.MAX_VALUE}) {
            String s = Decimal.format(v, 3);
            assertEquals(0, new BigDecimal(s).compareTo(new BigDecimal(v).setScale(3, java.math.RoundingMode.HALF_UP)), s);
            assertEquals(v, Double.parseDouble(s), Math.ulp(v), s);
        }
        assertEquals("100000000000000000000.000", Decimal.format(1e20, 3));
    }

    @Test
    void refusesNonFiniteValues() {
        assertThrows(IllegalArgumentException.class, () -> Decimal.format(Double.NaN, 3));
        assertThrows(IllegalArgumentException.class, () -> Decimal.format(Double.NEGATIVE_INFINITY, 3));
    }

    @Test
    void parsesWhatTheWritersWriteAndRefusesNanInfinityHexAndOverflow() {
        for (double v : new double[] {0, -1.5, 12.345, 1e-5, 6.02e23, Double.MAX_VALUE, Double.MIN_VALUE}) {
            assertEquals(v, Decimal.parse(Double.toString(v)));
            assertEquals(Double.parseDouble(Decimal.format(v, 6)), Decimal.parse(Decimal.format(v, 6)));
        }
        for (String bad : new String[] {"NaN", "Infinity", "-Infinity", "1e999", "0x1p3", "1d", "1f", "+1", " 1", "1.", ".5",
            "", "-", "1e", "1e123456", "١"}) {
            assertThrows(IllegalArgumentException.class, () -> Decimal.parse(bad), bad);
        }
        assertEquals(-12, Decimal.parseInt("-12", "frame"));
        assertEquals("frame '2147483648' is out of range",
                assertThrows(IllegalArgumentException.class, () -> Decimal.parseInt("2147483648", "frame")).getMessage());
        assertEquals("frame '1.0' is not an integer",
                assertThrows(IllegalArgumentException.class, () -> Decimal.parseInt("1.0", "frame")).getMessage());
    }
}
