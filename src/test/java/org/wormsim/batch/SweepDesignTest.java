package org.wormsim.batch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Json;

class SweepDesignTest {
    private static SweepSpec spec(String json) throws Exception {
        return SweepSpec.parse("spec.json", Json.mapper().readTree(json));
    }

    @Test
    void aGridIsTheProductOfTheValuesWithTheFirstKeySlowest() throws Exception {
        List<double[]> p = spec("{\"seconds\": 1, \"design\": \"grid\", \"parameters\": {\"a\": [1, 2], \"b\": [10, 20, 30]}}")
                .points();
        assertEquals(6, p.size());
        double[][] expected = {{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
        for (int i = 0; i < 6; i++) {
            assertArrayEquals(expected[i], p.get(i));
        }
    }

    @Test
    void aLatinHypercubePutsOnePointInEachStratumOfEveryKey() throws Exception {
        int n = 7;
        List<double[]> p = spec("{\"seconds\": 1, \"design\": \"lhs\", \"samples\": 7, \"seed\": 5, \"parameters\":"
                + " {\"a\": {\"lo\": 0, \"hi\": 7}, \"b\": {\"lo\": -1, \"hi\": 6}}}").points();
        assertEquals(n, p.size());
        for (int j = 0; j < 2; j++) {
            double lo = j == 0 ? 0 : -1;
            boolean[] hit = new boolean[n];
            for (double[] x : p) {
                int stratum = (int) Math.floor(x[j] - lo);
                assertTrue(stratum >= 0 && stratum < n, "in range: " + x[j]);
                assertTrue(!hit[stratum], "two points in stratum " + stratum + " of key " + j);
                hit[stratum] = true;
            }
        }
    }

    @Test
    void randomPointsAreInTheirRangesAndFollowTheSeedAlone() throws Exception {
        String json = "{\"seconds\": 1, \"design\": \"random\", \"samples\": 50, \"seed\": 9, \"parameters\":"
                + " {\"a\": {\"lo\": 2, \"hi\": 3}}}";
        List<double[]> p = spec(json).points();
        List<double[]> again = spec(json).points();
        for (int i = 0; i < p.size(); i++) {
            assertTrue(p.get(i)[0] >= 2 && p.get(i)[0] < 3, "in [2, 3): " + p.get(i)[0]);
            assertArrayEquals(p.get(i), again.get(i));
        }
        List<double[]> other = spec(json.replace("\"seed\": 9", "\"seed\": 10")).points();
        assertTrue(p.get(0)[0] != other.get(0)[0], "another seed, other points");
    }
}
