package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The row-by-row reduction keeps what a least-squares step reads: ‖J δ + r‖² for any δ, computed
 * here directly from the rows it was given.
 */
class TriangularRowsTest {
    private static double fullSum(double[][] j, double[] r, double[] d) {
        double sum = 0;
        for (int i = 0; i < r.length; i++) {
            double v = r[i];
            for (int k = 0; k < d.length; k++) {
                v += j[i][k] * d[k];
            }
            sum += v * v;
        }
        return sum;
    }

    private static double reducedSum(TriangularRows t, double[] d) {
        return fullSum(t.jacobian(), t.residuals(), d);
    }

    @Test
    void theReducedSystemHasTheSameSumOfSquaresForEveryStep() {
        Random rnd = new Random(7);
        int n = 6;
        int m = 40;
        double[][] j = new double[m][n];
        double[] r = new double[m];
        TriangularRows t = new TriangularRows(n);
        for (int i = 0; i < m; i++) {
            boolean zero = i % 3 == 0;
            for (int k = 0; k < n; k++) {
                j[i][k] = zero ? 0 : (i % 5 == 1 && k < 3 ? 0 : rnd.nextGaussian());
            }
            r[i] = zero ? 0 : rnd.nextGaussian();
            t.add(j[i], r[i]);
        }
        for (int trial = 0; trial < 5; trial++) {
            double[] d = new double[n];
            for (int k = 0; k < n; k++) {
                d[k] = trial == 0 ? 0 : rnd.nextGaussian();
            }
            double expected = fullSum(j, r, d);
            assertEquals(expected, reducedSum(t, d), 1e-9 * expected);
        }
        double[][] rj = t.jacobian();
        for (int i = 0; i <= n; i++) {
            for (int k = 0; k < Math.min(i, n); k++) {
                assertEquals(0, rj[i][k], "R is upper triangular");
            }
        }
    }

    @Test
    void fewerRowsThanUnknownsAreKeptExactly() {
        TriangularRows t = new TriangularRows(3);
        t.add(new double[] {0, 2, 1}, 3);
        assertEquals(49, reducedSum(t, new double[] {5, 2, 0}), 1e-12, "(0·5 + 2·2 + 1·0 + 3)²");
        assertEquals(0, reducedSum(new TriangularRows(3), new double[] {1, 1, 1}));
    }
}
