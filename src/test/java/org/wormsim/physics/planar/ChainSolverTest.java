package org.wormsim.physics.planar;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class ChainSolverTest {
    /** The O(n) recursion gives the same minimiser as assembling H = Jᵀ D J + G and solving densely. */
    @Test
    void recursionEqualsTheDenseNewtonSolve() {
        Random rnd = new Random(3);
        int n = 6;
        ChainSolver cs = new ChainSolver(n);
        double[][] dFull = new double[n][];
        for (int i = 0; i < n; i++) {
            double[][] a = new double[3][3];
            for (int r = 0; r < 4; r++) {
                double[] v = {rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()};
                double w = rnd.nextDouble();
                for (int p = 0; p < 3; p++) {
                    for (int q = 0; q < 3; q++) {
                        a[p][q] += w * v[p] * v[q];
                    }
                }
            }
            double[] packed = {a[0][0], a[0][1], a[0][2], a[1][1], a[1][2], a[2][2]};
            System.arraycopy(packed, 0, cs.d(), 6 * i, 6);
            dFull[i] = packed;
            for (int c = 0; c < 3; c++) {
                cs.f()[3 * i + c] = rnd.nextGaussian();
            }
        }
        for (int k = 0; k < n - 1; k++) {
            for (int c = 0; c < 3; c++) {
                cs.s()[3 * k + c] = rnd.nextGaussian();
            }
            cs.g()[k] = 0.1 + rnd.nextDouble();
            cs.c()[k] = rnd.nextGaussian();
        }
        assertTrue(cs.solve());
        // dense: unknowns z = (t0 (3), x_1..x_{n-1}); t_i = t0 + Σ_{k<i} S_k x_k
        int m = 3 + n - 1;
        double[][] h = new double[m][m];
        double[] rhs = new double[m];
        for (int i = 0; i < n; i++) {
            double[][] j = new double[3][m];
            for (int c = 0; c < 3; c++) {
                j[c][c] = 1;
            }
            for (int k = 0; k < i; k++) {
                for (int c = 0; c < 3; c++) {
                    j[c][3 + k] = cs.s()[3 * k + c];
                }
            }
            double[] p = dFull[i];
            double[][] d = {{p[0], p[1], p[2]}, {p[1], p[3], p[4]}, {p[2], p[4], p[5]}};
            for (int a = 0; a < m; a++) {
                for (int b = 0; b < m; b++) {
                    double s = 0;
                    for (int u = 0; u < 3; u++) {
                        for (int v = 0; v < 3; v++) {
                            s += j[u][a] * d[u][v] * j[v][b];
                        }
                    }
                    h[a][b] += s;
                }
                for (int u = 0; u < 3; u++) {
                    rhs[a] += j[u][a] * cs.f()[3 * i + u];
                }
            }
        }
        for (int k = 0; k < n - 1; k++) {
            h[3 + k][3 + k] += cs.g()[k];
            rhs[3 + k] += cs.c()[k];
        }
        double[] z = gauss(h, rhs);
        for (int c = 0; c < 3; c++) {
            assertEquals(z[c], cs.twist()[c], 1e-9);
        }
        for (int k = 0; k < n - 1; k++) {
            assertEquals(z[3 + k], cs.rate()[k], 1e-9);
        }
    }

    private static double[] gauss(double[][] a, double[] b) {
        int m = b.length;
        for (int p = 0; p < m; p++) {
            for (int r = p + 1; r < m; r++) {
                double f = a[r][p] / a[p][p];
                for (int c = p; c < m; c++) {
                    a[r][c] -= f * a[p][c];
                }
                b[r] -= f * b[p];
            }
        }
        double[] x = new double[m];
        for (int r = m - 1; r >= 0; r--) {
            double s = b[r];
            for (int c = r + 1; c < m; c++) {
                s -= a[r][c] * x[c];
            }
            x[r] = s / a[r][r];
        }
        return x;
    }
}
