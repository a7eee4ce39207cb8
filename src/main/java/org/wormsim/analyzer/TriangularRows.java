package org.wormsim.analyzer;

import java.util.Arrays;

/**
 * A least-squares system [J | r] reduced, row by row, to an upper-triangular R of n+1 rows for n
 * unknowns with RᵀR = [J | r]ᵀ[J | r]: the rows' Gram matrix is accumulated over each row's
 * nonzero entries only, then factored by Cholesky (Golub &amp; Van Loan, <i>Matrix Computations</i>,
 * §4.2 and §5.3; a pivot that vanishes, a column dependent on those before it, leaves its row of
 * R zero). The reduced system has the same ‖J δ + r‖² for every step δ, so the same sum of
 * squares and the same linear model as the rows it replaces: an optimiser that reads only those
 * (Levenberg–Marquardt) takes the same steps, up to rounding, on n+1 rows as on all of them, and
 * a zero row (a one-sided residual not active) costs nothing, a sparse one little. The Gram
 * matrix squares the system's condition number; the pose model's, whose columns are pixels and
 * lever arms of a few hundred pixels, stays far from double precision's limit. Written here
 * because Hipparchus decomposes whole matrices only.
 */
final class TriangularRows {
    private final int n;
    private final double[][] gram;
    private final int[] nonzero;
    private double[][] factor;

    /** An empty system of {@code unknowns} unknowns. */
    TriangularRows(int unknowns) {
        this.n = unknowns;
        this.gram = new double[unknowns + 1][unknowns + 1];
        this.nonzero = new int[unknowns + 1];
    }

    /**
     * Adds the row ({@code jacobianRow}, {@code residual}); {@code jacobianRow} (n entries) is
     * read, not kept.
     */
    void add(double[] jacobianRow, double residual) {
        int count = 0;
        for (int k = 0; k < n; k++) {
            if (jacobianRow[k] != 0) {
                nonzero[count++] = k;
            }
        }
        if (count == 0 && residual == 0) {
            return;
        }
        factor = null;
        for (int a = 0; a < count; a++) {
            int i = nonzero[a];
            double vi = jacobianRow[i];
            double[] gi = gram[i];
            for (int b = a; b < count; b++) {
                int j = nonzero[b];
                gi[j] += vi * jacobianRow[j];
            }
            gi[n] += vi * residual;
        }
        gram[n][n] += residual * residual;
    }

    /** The reduced residuals, n+1 values: the last column of R. */
    double[] residuals() {
        double[][] r = factor();
        double[] out = new double[n + 1];
        for (int i = 0; i <= n; i++) {
            out[i] = r[i][n];
        }
        return out;
    }

    /** The reduced Jacobian, (n+1) × n: the first n columns of R. */
    double[][] jacobian() {
        double[][] r = factor();
        double[][] out = new double[n + 1][];
        for (int i = 0; i <= n; i++) {
            out[i] = Arrays.copyOf(r[i], n);
        }
        return out;
    }

    /** R, upper triangular: the Cholesky factor of the Gram matrix (its upper triangle). */
    private double[][] factor() {
        if (factor != null) {
            return factor;
        }
        int m = n + 1;
        double[][] r = new double[m][m];
        for (int k = 0; k < m; k++) {
            double d = gram[k][k];
            for (int i = 0; i < k; i++) {
                d -= r[i][k] * r[i][k];
            }
            if (!(d > 1e-13 * gram[k][k]) || d <= 0) {
                continue;
            }
            double rkk = Math.sqrt(d);
            r[k][k] = rkk;
            for (int j = k + 1; j < m; j++) {
                double s = gram[k][j];
                for (int i = 0; i < k; i++) {
                    s -= r[i][k] * r[i][j];
                }
                r[k][j] = s / rkk;
            }
        }
        factor = r;
        return r;
    }
}
