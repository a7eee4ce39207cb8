package org.wormsim.physics.planar;

/**
 * Exact O(n) minimiser of a quadratic over a serial chain of planar rigid bodies, in reduced
 * coordinates: the base body's twist t_0 = (ω, v_x, v_y) (angular rate and the velocity of the
 * body-fixed point at a reference point R) and one scalar rate x_k per pin joint, with
 * t_{k+1} = t_k + S_k x_k. The objective is
 *
 * <pre>
 *   Σ_i ( ½ t_iᵀ D_i t_i − f_iᵀ t_i )  +  Σ_k ( ½ g_k x_k² − c_k x_k ),   D_i ⪰ 0, g_k &gt; 0.
 * </pre>
 *
 * It is solved by dynamic programming from the tail (the value function of the sub-chain behind
 * joint k is a quadratic ½ tᵀ A_k t − b_kᵀ t; eliminating x_k is a rank-one Schur complement),
 * which is the articulated-body recursion of Featherstone applied to the Newton system of the step
 * solver. Cost: about 60 flops per joint; no allocation.
 */
final class ChainSolver {
    private final int n;
    /** Per body: packed symmetric D (00, 01, 02, 11, 12, 22). */
    private final double[] dMat;
    /** Per body: linear term f (3). */
    private final double[] f;
    /** Per joint: unit twist S (3). */
    private final double[] s;
    private final double[] g;
    private final double[] c;
    /** Solution: per body twist (3) and per joint rate. */
    private final double[] twist;
    private final double[] rate;
    private final double[] uVec;
    /** Per joint: 1/d_k, the inverse of its articulated pivot. */
    private final double[] dInv;
    private final double[] eJ;

    ChainSolver(int bodies) {
        this.n = bodies;
        dMat = new double[6 * bodies];
        f = new double[3 * bodies];
        s = new double[3 * (bodies - 1)];
        g = new double[bodies - 1];
        c = new double[bodies - 1];
        twist = new double[3 * bodies];
        rate = new double[bodies - 1];
        uVec = new double[3 * (bodies - 1)];
        dInv = new double[bodies - 1];
        eJ = new double[bodies - 1];
    }

    double[] d() {
        return dMat;
    }

    double[] f() {
        return f;
    }

    double[] s() {
        return s;
    }

    double[] g() {
        return g;
    }

    double[] c() {
        return c;
    }

    /** Twists of the bodies at the minimum, 3 per body. */
    double[] twist() {
        return twist;
    }

    /** Joint rates at the minimum. */
    double[] rate() {
        return rate;
    }

    /**
     * Minimises the quadratic set up in {@link #d}, {@link #f}, {@link #s}, {@link #g}, {@link #c}.
     *
     * @return false when the base's articulated matrix is not positive definite (no unique minimum)
     */
    boolean solve() {
        int last = n - 1;
        double a00 = dMat[6 * last];
        double a01 = dMat[6 * last + 1];
        double a02 = dMat[6 * last + 2];
        double a11 = dMat[6 * last + 3];
        double a12 = dMat[6 * last + 4];
        double a22 = dMat[6 * last + 5];
        double b0 = f[3 * last];
        double b1 = f[3 * last + 1];
        double b2 = f[3 * last + 2];
        for (int k = n - 2; k >= 0; k--) {
            double s0 = s[3 * k];
            double s1 = s[3 * k + 1];
            double s2 = s[3 * k + 2];
            double u0 = a00 * s0 + a01 * s1 + a02 * s2;
            double u1 = a01 * s0 + a11 * s1 + a12 * s2;
            double u2 = a02 * s0 + a12 * s1 + a22 * s2;
            double d = g[k] + s0 * u0 + s1 * u1 + s2 * u2;
            double e = c[k] + s0 * b0 + s1 * b1 + s2 * b2;
            uVec[3 * k] = u0;
            uVec[3 * k + 1] = u1;
            uVec[3 * k + 2] = u2;
            double inv = 1.0 / d;
            dInv[k] = inv;
            eJ[k] = e;
            int o = 6 * k;
            a00 = dMat[o] + a00 - u0 * u0 * inv;
            a01 = dMat[o + 1] + a01 - u0 * u1 * inv;
            a02 = dMat[o + 2] + a02 - u0 * u2 * inv;
            a11 = dMat[o + 3] + a11 - u1 * u1 * inv;
            a12 = dMat[o + 4] + a12 - u1 * u2 * inv;
            a22 = dMat[o + 5] + a22 - u2 * u2 * inv;
            double r = e * inv;
            b0 = f[3 * k] + b0 - u0 * r;
            b1 = f[3 * k + 1] + b1 - u1 * r;
            b2 = f[3 * k + 2] + b2 - u2 * r;
        }
        // Cholesky of the 3×3 base matrix, then A t = b.
        if (!(a00 > 0)) {
            return false;
        }
        double l00 = Math.sqrt(a00);
        double l10 = a01 / l00;
        double l20 = a02 / l00;
        double p11 = a11 - l10 * l10;
        if (!(p11 > 0)) {
            return false;
        }
        double l11 = Math.sqrt(p11);
        double l21 = (a12 - l20 * l10) / l11;
        double p22 = a22 - l20 * l20 - l21 * l21;
        if (!(p22 > 0)) {
            return false;
        }
        double l22 = Math.sqrt(p22);
        double y0 = b0 / l00;
        double y1 = (b1 - l10 * y0) / l11;
        double y2 = (b2 - l20 * y0 - l21 * y1) / l22;
        double t2 = y2 / l22;
        double t1 = (y1 - l21 * t2) / l11;
        double t0 = (y0 - l10 * t1 - l20 * t2) / l00;
        twist[0] = t0;
        twist[1] = t1;
        twist[2] = t2;
        for (int k = 0; k < n - 1; k++) {
            double x = (eJ[k] - uVec[3 * k] * t0 - uVec[3 * k + 1] * t1 - uVec[3 * k + 2] * t2) * dInv[k];
            rate[k] = x;
            t0 += s[3 * k] * x;
            t1 += s[3 * k + 1] * x;
            t2 += s[3 * k + 2] * x;
            twist[3 * k + 3] = t0;
            twist[3 * k + 4] = t1;
            twist[3 * k + 5] = t2;
        }
        return true;
    }
}
