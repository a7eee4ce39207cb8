package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.wormsim.base.GrayImage;

class MicroscopeOpticsTest {
    private static GrayImage flat(int w, int h, int grey) {
        byte[] p = new byte[w * h];
        Arrays.fill(p, (byte) grey);
        return GrayImage.wrap(w, h, p);
    }

    private static double mean(GrayImage f, int x0, int y0, int x1, int y1) {
        double s = 0;
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                s += f.get(x, y);
            }
        }
        return s / ((x1 - x0) * (y1 - y0));
    }

    @Test
    void noiseDependsOnlyOnSeedAndFrameIndex() {
        GrayImage in = flat(64, 48, 200);
        MicroscopeOptics a = MicroscopeOptics.standard(5);
        MicroscopeOptics b = MicroscopeOptics.standard(5);
        assertArrayEquals(a.apply(in, 3).toArray(), b.apply(in, 3).toArray());
        assertFalse(Arrays.equals(a.apply(in, 3).toArray(), a.apply(in, 4).toArray()));
    }

    @Test
    void illuminationIsUnevenAndDarkerInTheCorners() {
        GrayImage out = new MicroscopeOptics(0, 0, 0.2, 0, 1).apply(flat(200, 150, 200), 0);
        double centre = mean(out, 90, 65, 110, 85);
        double corner = mean(out, 0, 0, 10, 10);
        assertTrue(centre > 190, "centre " + centre);
        assertTrue(corner < centre - 20, "corner " + corner + " vs centre " + centre);
    }

    @Test
    void sensorNoiseHasTheRequestedSpread() {
        GrayImage out = new MicroscopeOptics(0, 4, 0, 0, 2).apply(flat(200, 200, 128), 0);
        double m = mean(out, 0, 0, 200, 200);
        double v = 0;
        for (int y = 0; y < 200; y++) {
            for (int x = 0; x < 200; x++) {
                v += (out.get(x, y) - m) * (out.get(x, y) - m);
            }
        }
        assertEquals(128, m, 0.2);
        assertEquals(4, Math.sqrt(v / 40_000), 0.3);
    }

    @Test
    void blurSoftensAnEdgeButKeepsItsPlace() {
        byte[] p = new byte[40 * 10];
        for (int y = 0; y < 10; y++) {
            for (int x = 0; x < 40; x++) {
                p[y * 40 + x] = (byte) (x < 20 ? 50 : 200);
            }
        }
        GrayImage out = new MicroscopeOptics(1.5, 0, 0, 0, 1).apply(GrayImage.wrap(40, 10, p), 0);
        assertEquals(50, out.get(5, 5));
        assertEquals(200, out.get(35, 5));
        assertTrue(out.get(19, 5) > 60 && out.get(19, 5) < 125, "soft edge " + out.get(19, 5));
        assertEquals(250, out.get(19, 5) + out.get(20, 5), 2, "symmetric about the edge");
    }
}
