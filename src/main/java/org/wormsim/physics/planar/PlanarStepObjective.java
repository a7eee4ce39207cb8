package org.wormsim.physics.planar;

/**
 * The convex objective of one implicit (backward-Euler) step of the planar worm, an incremental
 * potential in the velocities (Kane, Marsden, Ortiz &amp; West 2000; Moreau's sweeping process for
 * the friction):
 *
 * <pre>
 *   Φ(u) = Σ_i ½ (t_i − t_i⁻)ᵀ M_i (t_i − t_i⁻)                       inertia (momentum of the last step)
 *        + Σ_k [ E_k(θ_k + h x_k) + ½ h b'_k x_k² ]                  joint energy at the END of the step + damping
 *        + Σ_k ½ K_k (θ_k + h x_k − θ*_k)²                           posture servo (a replay; K_k = 0 otherwise)
 *        + h Σ_rows w_r ψ_ε(a_rᵀ t_i)                                Coulomb dissipation N(μ_ax|v_ax| + μ_lat|v_lat|)
 * </pre>
 *
 * over u = (t_0, x_1 … x_{n−1}): the base twist and the joint rates (reduced coordinates; the pin
 * joints hold exactly). Its stationarity condition is the backward-Euler equation
 * M(v − v⁻) = h(τ(θ_{n+1}) − b'ω − f), f in the Coulomb set. E_k is the convex, piecewise-quadratic
 * energy of {@link PlanarJointLaw} (so the elastic torque is fully implicit, not linearised). The
 * friction rows ({@link PlanarBodyRows}: the contact corners merged exactly, N = mg/4 a corner) are
 * each bounded independently (ODE's friction pyramid). Directions and lever arms are frozen at the
 * start of the step, as in ODE. A viscous law puts linear drag rows in their place.
 *
 * <p>ψ_ε is |s| with the kink rounded by a quadratic (Huber) over |s| &lt; ε: the friction force is
 * exactly Coulomb (w·sign s) once the contact slides faster than ε, and a stuck contact may creep at
 * most ε. Φ is then C¹ and piecewise quadratic. A <em>pattern</em> names one quadratic piece: per
 * row, whether it slides backward (0), is in the rounded band (1) or slides forward (2), then per
 * joint the linear piece of its torque law. This class evaluates Φ on a piece (gradient and Hessian
 * into {@link ChainSolver}), along a search direction (the exact line search of
 * {@link BreakpointLineSearch}) and classifies a point's pattern; {@link PlanarStepSolver} minimises it.
 */
final class PlanarStepObjective {
    private static final int ROWS = PlanarBodyRows.ROWS;
    private final int n;
    private double h;
    private final double eps;
    private final PlanarJointLaw law;
    private final PlanarBodyRows rows;
    private final double[] rowA;
    private final double[] rowW;
    private final double[] rowC;
    /** Each row's velocity a_rᵀ t at the iterate of the last {@link #assemble}, m/s. */
    private final double[] rowV;
    private final double[] rowHw;
    private final double[] rowK;
    private final double[] mass;
    private final double[] tPrev;
    private final double[] theta0;
    private final double[] drive;
    private final double[] bFit;
    /** The stiffness, step and damping {@code bFit} was last fitted for, per joint (NaN: never). */
    private final double[] fitStiffness;
    private final double[] fitStep;
    private final double[] fitDamping;
    private final double[] servoK;
    private final double[] servoTarget;
    private final BreakpointLineSearch lineSearch;
    private long searches;
    private double searchSlope0;

    /**
     * @param bodies number of segments
     * @param stepS step h, s
     * @param frictionSmoothing ε, m/s: width of the rounded Coulomb kink (the one {@code rows} was made with)
     * @param rows the bodies' mass blocks and rows, set by the caller before each solve
     */
    PlanarStepObjective(int bodies, double stepS, double frictionSmoothing, PlanarJointLaw law, PlanarBodyRows rows) {
        this.n = bodies;
        this.h = stepS;
        this.eps = frictionSmoothing;
        this.law = law;
        this.rows = rows;
        this.lineSearch = new BreakpointLineSearch(2 * ROWS * bodies + law.breakpointCount() * (bodies - 1));
        rowA = rows.directions();
        rowW = rows.bounds();
        rowC = rows.drags();
        rowHw = rows.stepBounds();
        rowK = rows.bandCurvatures();
        mass = rows.mass();
        tPrev = rows.previousTwists();
        rowV = new double[ROWS * bodies];
        theta0 = new double[bodies - 1];
        drive = new double[bodies - 1];
        bFit = new double[bodies - 1];
        fitStiffness = new double[bodies - 1];
        fitStep = new double[bodies - 1];
        fitDamping = new double[bodies - 1];
        java.util.Arrays.fill(fitStiffness, Double.NaN);
        servoK = new double[bodies - 1];
        servoTarget = new double[bodies - 1];
    }

    /** Friction or drag rows, the first entries of a pattern. */
    int rowCount() {
        return ROWS * n;
    }

    /** Length of a pattern: one entry per row, then one per joint. */
    int patternLength() {
        return ROWS * n + n - 1;
    }

    /** Readies the rows for the coming solve (after the step and every body are set). */
    void prepare() {
        rows.prepare(h);
    }

    /** Step length h of the coming solve, s (set before {@link #setJoint}). */
    void setStep(double stepS) {
        this.h = stepS;
    }

    /** The step length h, s. */
    double step() {
        return h;
    }

    /**
     * Sets joint {@code k}'s bend at the step start, muscle drive, the damping the muscles' force–velocity
     * law adds this step (N·m·s/rad, ≥ 0) and whether to fit the damping exponentially.
     */
    void setJoint(int k, double theta, double u, double extraDamping, boolean fitted) {
        theta0[k] = theta;
        drive[k] = u;
        double b = law.damping() + extraDamping;
        if (!fitted) {
            bFit[k] = b;
            return;
        }
        // the fitted damping depends only on h, the piece's stiffness and the damping: most steps reuse the last one's
        double stiffness = law.stiffness(theta, u);
        if (stiffness != fitStiffness[k] || h != fitStep[k] || b != fitDamping[k]) {
            fitStiffness[k] = stiffness;
            fitStep[k] = h;
            fitDamping[k] = b;
            bFit[k] = law.fittedDamping(h, stiffness, b);
        }
    }

    /**
     * Drives joint {@code k} toward bend {@code targetRad} at the end of the step with a servo of
     * stiffness {@code stiffness} N·m/rad ({@link org.wormsim.physics.PostureServo}); 0 removes it.
     */
    void setServo(int k, double stiffness, double targetRad) {
        servoK[k] = stiffness;
        servoTarget[k] = targetRad;
    }

    /**
     * Exact line search from the iterate (tw, x) along (dT, dX): the minimiser over α ∈ [0, 1] of
     * Φ(u + αΔ), from φ'(0), φ''(0⁺) and the breakpoints where a friction row enters or leaves its
     * rounded band or a joint changes piece. Stores φ'(0) for {@link #slope0}. The rows' velocities
     * and the joints' terms are read from the last {@link #assemble} (its row velocities,
     * {@code chain}'s c and g, the pieces in {@code pattern}), which must have been made at this
     * iterate on its own pattern.
     */
    double search(double[] tw, double[] x, double[] dT, double[] dX, byte[] pattern, ChainSolver chain) {
        searches++;
        lineSearch.clear();
        double f = 0;
        double s = 0;
        for (int i = 0; i < n; i++) {
            int o = 6 * i;
            int q = 3 * i;
            double d0 = dT[q];
            double d1 = dT[q + 1];
            double d2 = dT[q + 2];
            double e0 = tw[q] - tPrev[q];
            double e1 = tw[q + 1] - tPrev[q + 1];
            double e2 = tw[q + 2] - tPrev[q + 2];
            double m0 = mass[o] * d0 + mass[o + 1] * d1 + mass[o + 2] * d2;
            double m1 = mass[o + 1] * d0 + mass[o + 3] * d1 + mass[o + 4] * d2;
            double m2 = mass[o + 2] * d0 + mass[o + 4] * d1 + mass[o + 5] * d2;
            f += m0 * e0 + m1 * e1 + m2 * e2;
            s += m0 * d0 + m1 * d1 + m2 * d2;
            for (int r = ROWS * i; r < ROWS * i + ROWS; r++) {
                double a0 = rowA[3 * r];
                double a1 = rowA[3 * r + 1];
                double a2 = rowA[3 * r + 2];
                double v = rowV[r];
                double dv = a0 * d0 + a1 * d1 + a2 * d2;
                double hc = h * rowC[r];
                if (hc != 0) {
                    f += hc * v * dv;
                    s += hc * dv * dv;
                }
                double hw = rowHw[r];
                if (hw == 0) {
                    continue;
                }
                f += (v >= eps ? hw : v <= -eps ? -hw : rowK[r] * v) * dv;
                boolean inBand = Math.abs(v) < eps || (v == eps && dv < 0) || (v == -eps && dv > 0);
                double vEnd = v + dv;
                boolean crosses = dv != 0 && !(v > eps && vEnd > eps) && !(v < -eps && vEnd < -eps);
                if (!inBand && !crosses) {
                    continue;
                }
                double curv = rowK[r] * dv * dv;
                if (inBand) {
                    s += curv;
                }
                if (crosses) {
                    double inv = 1 / dv;
                    double lo = (-eps - v) * inv;
                    double hi = (eps - v) * inv;
                    if (lo > 0 && lo <= 1) {
                        lineSearch.add(lo, dv > 0 ? curv : -curv);
                    }
                    if (hi > 0 && hi <= 1) {
                        lineSearch.add(hi, dv > 0 ? -curv : curv);
                    }
                }
            }
        }
        int breaks = law.breakpointCount();
        double[] c = chain.c();
        double[] g = chain.g();
        int base = ROWS * n;
        for (int k = 0; k < n - 1; k++) {
            double th = theta0[k] + h * x[k];
            double dth = h * dX[k];
            double u = drive[k];
            int piece = pattern[base + k];
            // the assembled gradient −c and curvature g at the iterate, unless θ sits on a breakpoint
            // and the direction leaves it to the right, onto the next piece
            f += -c[k] * dX[k];
            if (dth > 0 && piece < breaks && th == law.breakpoint(piece)) {
                piece++;
                s += h * (h * (law.stiffnessOnPiece(u, piece) + servoK[k]) + bFit[k]) * dX[k] * dX[k];
            } else {
                s += g[k] * dX[k] * dX[k];
            }
            int pieceEnd = dth == 0 ? piece : law.piece(th + dth);
            if (pieceEnd != piece) {
                // only the breakpoints between θ and θ + Δθ (and one beyond each, for round-off) can be
                // crossed; on one piece none is (one at exactly α = 1 would not move the root)
                int last = Math.min(breaks - 1, Math.max(piece, pieceEnd));
                double scale = h * h * dX[k] * dX[k];
                for (int b = Math.max(0, Math.min(piece, pieceEnd) - 1); b <= last; b++) {
                    double alpha = (law.breakpoint(b) - th) / dth;
                    if (alpha > 0 && alpha <= 1) {
                        double jump = scale * (law.stiffnessOnPiece(u, b + 1) - law.stiffnessOnPiece(u, b));
                        lineSearch.add(alpha, dth > 0 ? jump : -jump);
                    }
                }
            }
        }
        searchSlope0 = f;
        if (!(f < 0)) {
            return 0;
        }
        return lineSearch.root(f, s);
    }

    /** φ'(0) of the last {@link #search}: negative along a descent direction. */
    double slope0() {
        return searchSlope0;
    }

    /** Line searches since construction (diagnostics). */
    long searches() {
        return searches;
    }

    /**
     * Gradient (as −f, −c) and Hessian (D, g) at the iterate (tw, x) of the quadratic piece of Φ that
     * holds it, or, with {@code keepPattern}, of the piece recorded in {@code pattern} (extended
     * beyond its borders), into {@code chain}; records the pattern used in {@code pattern}.
     */
    void assemble(double[] tw, double[] x, boolean keepPattern, byte[] pattern, ChainSolver chain) {
        double[] d = chain.d();
        double[] f = chain.f();
        for (int i = 0; i < n; i++) {
            int o = 6 * i;
            int q = 3 * i;
            double t0 = tw[q];
            double t1 = tw[q + 1];
            double t2 = tw[q + 2];
            double e0 = t0 - tPrev[q];
            double e1 = t1 - tPrev[q + 1];
            double e2 = t2 - tPrev[q + 2];
            double g0 = mass[o] * e0 + mass[o + 1] * e1 + mass[o + 2] * e2;
            double g1 = mass[o + 1] * e0 + mass[o + 3] * e1 + mass[o + 4] * e2;
            double g2 = mass[o + 2] * e0 + mass[o + 4] * e1 + mass[o + 5] * e2;
            double d00 = mass[o];
            double d01 = mass[o + 1];
            double d02 = mass[o + 2];
            double d11 = mass[o + 3];
            double d12 = mass[o + 4];
            double d22 = mass[o + 5];
            for (int r = ROWS * i; r < ROWS * i + ROWS; r++) {
                double a0 = rowA[3 * r];
                double a1 = rowA[3 * r + 1];
                double a2 = rowA[3 * r + 2];
                double v = a0 * t0 + a1 * t1 + a2 * t2;
                rowV[r] = v;
                double hw = rowHw[r];
                // a row is viscous (c > 0, w = 0) or Coulomb: one curvature k at most
                double k = h * rowC[r];
                double force = k * v;
                if (hw > 0) {
                    int piece = keepPattern ? pattern[r] : v >= eps ? 2 : v <= -eps ? 0 : 1;
                    pattern[r] = (byte) piece;
                    if (piece == 2) {
                        force = hw;
                    } else if (piece == 0) {
                        force = -hw;
                    } else {
                        k = rowK[r];
                        force = k * v;
                    }
                } else {
                    pattern[r] = 1;
                }
                if (k != 0) {
                    d00 += k * a0 * a0;
                    d01 += k * a0 * a1;
                    d02 += k * a0 * a2;
                    d11 += k * a1 * a1;
                    d12 += k * a1 * a2;
                    d22 += k * a2 * a2;
                }
                g0 += force * a0;
                g1 += force * a1;
                g2 += force * a2;
            }
            d[o] = d00;
            d[o + 1] = d01;
            d[o + 2] = d02;
            d[o + 3] = d11;
            d[o + 4] = d12;
            d[o + 5] = d22;
            f[q] = -g0;
            f[q + 1] = -g1;
            f[q + 2] = -g2;
        }
        double[] g = chain.g();
        double[] c = chain.c();
        int base = ROWS * n;
        for (int k = 0; k < n - 1; k++) {
            double th = theta0[k] + h * x[k];
            int piece = keepPattern ? pattern[base + k] : law.piece(th);
            pattern[base + k] = (byte) piece;
            c[k] = -h * (-law.torqueOnPiece(th, drive[k], piece) + servoK[k] * (th - servoTarget[k]) + bFit[k] * x[k]);
            g[k] = h * (h * (law.stiffnessOnPiece(drive[k], piece) + servoK[k]) + bFit[k]);
        }
    }

    /** Records in {@code out} the pattern (row bands, joint pieces) at (tw, x) + (dT, dX). */
    void classify(double[] tw, double[] x, double[] dT, double[] dX, byte[] out) {
        for (int i = 0; i < n; i++) {
            int q = 3 * i;
            double t0 = tw[q] + dT[q];
            double t1 = tw[q + 1] + dT[q + 1];
            double t2 = tw[q + 2] + dT[q + 2];
            for (int r = ROWS * i; r < ROWS * i + ROWS; r++) {
                double v = rowA[3 * r] * t0 + rowA[3 * r + 1] * t1 + rowA[3 * r + 2] * t2;
                out[r] = (byte) (rowW[r] == 0 || Math.abs(v) < eps ? 1 : v > 0 ? 2 : 0);
            }
        }
        int base = ROWS * n;
        for (int k = 0; k < n - 1; k++) {
            out[base + k] = (byte) law.piece(theta0[k] + h * (x[k] + dX[k]));
        }
    }
}
