package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.hipparchus.linear.ArrayRealVector;
import org.hipparchus.linear.RealMatrix;
import org.hipparchus.linear.RealVector;
import org.hipparchus.util.Pair;
import org.junit.jupiter.api.Test;

/**
 * The pose model's residuals on a smooth distance map (a band 5 px either side of a sine): its
 * analytic Jacobian against central differences, where the class says it is exact, and the
 * reduced rows the optimiser reads against all of them (same sum of squares, same normal
 * equations JᵀJ and Jᵀr).
 */
class PoseModelTest {
    private static final int N = 12;
    private static final int W = 160;
    private static final int H = 80;

    private static PoseModel model() {
        return model(false);
    }

    /** With {@code evenWidth} the body is 4 px wide throughout, so a coverage row's half-width does not move along it. */
    private static PoseModel model(boolean evenWidth) {
        float[] sdf = new float[W * H];
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                sdf[y * W + x] = (float) (5 - Math.abs(y - 40 - 8 * Math.sin(x / 20.0)));
            }
        }
        double[] half = new double[N + 1];
        for (int i = 0; i <= N; i++) {
            half[i] = evenWidth ? 4 : 4 * Math.sqrt(Math.max(0.1, 1 - Math.pow(2.0 * i / N - 1, 2)));
        }
        double[] cx = new double[40];
        double[] cy = new double[40];
        for (int i = 0; i < cx.length; i++) {
            cx[i] = 20.3 + 3.1 * i;
            cy[i] = 40.2 + 8 * Math.sin(cx[i] / 20.0) + (i % 3 - 1) * 3.7;
        }
        return new PoseModel(N, sdf, W, H, half, cx, cy, start(), 100, new PoseModel.Weights(0.3, 0.15, 0.5));
    }

    /** A start a little off the band: not at any kink of the residuals. */
    private static double[] start() {
        double[] xy = new double[2 * (N + 1)];
        for (int k = 0; k <= N; k++) {
            xy[2 * k] = 30.37 + 8.13 * k;
            xy[2 * k + 1] = 41.29 + 7 * Math.sin(xy[2 * k] / 21.0);
        }
        return PoseModel.parameters(N, xy);
    }

    /**
     * Exact for the medial, coverage (on an even width), smoothness and prior (but for ds, their
     * factor) and length rows, whose order the class javadoc gives.
     */
    @Test
    void theAnalyticJacobianMatchesCentralDifferences() {
        PoseModel m = model(true);
        int scaled = 2 * N + 1 + 40;
        double[] p = start();
        RealMatrix j = m.full(new ArrayRealVector(p)).getSecond();
        double h = 1e-6;
        for (int k = 0; k < p.length; k++) {
            double[] a = p.clone();
            double[] b = p.clone();
            a[k] += h;
            b[k] -= h;
            RealVector ra = m.full(new ArrayRealVector(a)).getFirst();
            RealVector rb = m.full(new ArrayRealVector(b)).getFirst();
            for (int i = 0; i < ra.getDimension(); i++) {
                if (k == 3 && i >= scaled && i < ra.getDimension() - 1) {
                    continue;
                }
                double numeric = (ra.getEntry(i) - rb.getEntry(i)) / (2 * h);
                assertEquals(numeric, j.getEntry(i, k), 1e-4 * Math.max(1, Math.abs(numeric)),
                        "row " + i + ", parameter " + k);
            }
        }
    }

    @Test
    void theReducedRowsKeepTheSumOfSquaresAndTheNormalEquations() {
        PoseModel m = model();
        RealVector p = new ArrayRealVector(start());
        Pair<RealVector, RealMatrix> all = m.full(p);
        Pair<RealVector, RealMatrix> reduced = m.value(p);
        assertEquals(m.residualCount(), reduced.getFirst().getDimension());
        double ss = all.getFirst().dotProduct(all.getFirst());
        assertEquals(ss, reduced.getFirst().dotProduct(reduced.getFirst()), 1e-9 * ss);
        RealMatrix jtj = all.getSecond().transposeMultiply(all.getSecond());
        RealMatrix rtr = reduced.getSecond().transposeMultiply(reduced.getSecond());
        RealVector jtr = all.getSecond().transpose().operate(all.getFirst());
        RealVector rtv = reduced.getSecond().transpose().operate(reduced.getFirst());
        for (int a = 0; a < jtj.getRowDimension(); a++) {
            assertEquals(jtr.getEntry(a), rtv.getEntry(a), 1e-9 * (1 + Math.abs(jtr.getEntry(a))));
            for (int b = 0; b < jtj.getColumnDimension(); b++) {
                assertEquals(jtj.getEntry(a, b), rtr.getEntry(a, b), 1e-9 * (1 + Math.abs(jtj.getEntry(a, b))));
            }
        }
    }
}
