package org.wormsim.physics.planar;

/**
 * One implicit (backward-Euler) step of the planar worm as an incremental convex minimisation in
 * the velocities (Kane, Marsden, Ortiz &amp; West 2000; Moreau's sweeping process for the friction):
 *
 * <pre>
 *   Φ(u) = Σ_i ½ (t_i − t_i⁻)ᵀ M_i (t_i − t_i⁻)                       inertia (momentum of the last step)
 *        + Σ_k [ E_k(θ_k + h x_k) + ½ h b'_k x_k² ]                  joint energy at the END of the step + damping
 *        + h Σ_rows w_r ψ_ε(a_rᵀ t_i)                                Coulomb dissipation N(μ_ax|v_ax| + μ_lat|v_lat|)
 * </pre>
 *
 * over u = (t_0, x_1 … x_{n−1}): the base twist and the joint rates (reduced coordinates; the pin
 * joints hold exactly). Its stationarity condition is the backward-Euler equation
 * M(v − v⁻) = h(τ(θ_{n+1}) − b'ω − f), f in the Coulomb set. E_k is the convex, piecewise-quadratic energy of {@link PlanarJointLaw}
 * (so the elastic torque is fully implicit, not linearised). The friction rows are the contact
 * corners merged exactly: a box's two corners at the same axial position share one lateral
 * velocity, and the two at the same side share one axial velocity, so 4 corners with N = mg/4 give
 * 2 axial rows (at ±r, weight 2μ_ax N) and 2 lateral rows (at ±l/2, weight 2μ_lat N), each bounded
 * independently (ODE's friction pyramid). Directions and lever arms are frozen at the start of the
 * step, as in ODE.
 *
 * <p>ψ_ε is |s| with the kink rounded by a quadratic (Huber) over |s| &lt; ε: the friction force is
 * exactly Coulomb (w·sign s) once the contact slides faster than ε, and a stuck contact may creep at
 * most ε. Φ is then C¹ and piecewise quadratic; Newton's method with an exact line search on the
 * piecewise-linear derivative terminates when the active pattern (which rows stick, which linear
 * piece each joint is on) stops changing and the full step is taken: the minimiser of that piece is
 * then the exact minimiser. The Newton system is solved in O(n) by {@link ChainSolver}.
 */
final class PlanarStepSolver {
    private static final int ROWS = 4;
    private final int n;
    private double h;
    private final double eps;
    private final int maxIterations;
    /** A joint-angle change this small over a step is round-off (10⁻¹⁰ of the pressure's ε). */
    private static final double ROUND_OFF_RAD = 1e-12;
    private final PlanarJointLaw law;
    private final ChainSolver chain;
    private final double[] rowA;
    private final double[] rowW;
    private final double[] rowC;
    private final double[] mass;
    private final double[] tPrev;
    private final double[] theta0;
    private final double[] drive;
    private final double[] bFit;
    /** Iterate: twists (3 per body) and joint rates. */
    private final double[] tw;
    private final double[] x;
    private final byte[] pattern;
    private final byte[] trialPattern;
    private int lastIterations;
    private boolean havePattern;
    private long searches;
    private double searchSlope0;
    private final BreakpointLineSearch lineSearch;
    private boolean lastConverged;

    /**
     * @param bodies number of segments
     * @param stepS step h, s
     * @param frictionSmoothing ε, m/s: width of the rounded Coulomb kink
     * @param maxIterations Newton iteration cap
     */
    PlanarStepSolver(int bodies, double stepS, double frictionSmoothing, int maxIterations, PlanarJointLaw law) {
        this.n = bodies;
        this.h = stepS;
        this.eps = frictionSmoothing;
        this.maxIterations = maxIterations;
        this.law = law;
        this.chain = new ChainSolver(bodies);
        this.lineSearch = new BreakpointLineSearch(2 * ROWS * bodies + law.breakpointCount() * (bodies - 1));
        rowA = new double[3 * ROWS * bodies];
        rowW = new double[ROWS * bodies];
        rowC = new double[ROWS * bodies];
        mass = new double[6 * bodies];
        tPrev = new double[3 * bodies];
        theta0 = new double[bodies - 1];
        drive = new double[bodies - 1];
        bFit = new double[bodies - 1];
        tw = new double[3 * bodies];
        x = new double[bodies - 1];
        pattern = new byte[ROWS * bodies + bodies - 1];
        trialPattern = new byte[pattern.length];
    }

    /** Sets body {@code i}'s mass block and Coulomb friction rows from its pose relative to the reference point. */
    void setBody(int i, double cx, double cy, double ex, double ey, double halfLength, double radius,
            double m, double inertia, double normalPerCorner, double muAx, double muLat) {
        massBlock(i, cx, cy, m, inertia);
        double nx = -ey;
        double ny = ex;
        int r = ROWS * i;
        // axial rows: direction e, through the corners at ±r across the body
        row(r, cx + radius * nx, cy + radius * ny, ex, ey, 2 * muAx * normalPerCorner, 0);
        row(r + 1, cx - radius * nx, cy - radius * ny, ex, ey, 2 * muAx * normalPerCorner, 0);
        // lateral rows: direction n, through the corners at ±l/2 along the body
        row(r + 2, cx + halfLength * ex, cy + halfLength * ey, nx, ny, 2 * muLat * normalPerCorner, 0);
        row(r + 3, cx - halfLength * ex, cy - halfLength * ey, nx, ny, 2 * muLat * normalPerCorner, 0);
    }

    /**
     * Sets body {@code i}'s mass block and viscous drag rows: the drag of its length 2·halfLength
     * distributed uniformly along the axis, integrated exactly by one axial row at the centre
     * (coefficient c_ax·l) and two lateral rows at the Gauss points ±l/(2√3) (c_lat·l/2 each: the
     * same force and the same yaw torque c_lat l³ω/12 as the distributed drag).
     */
    void setBodyViscous(int i, double cx, double cy, double ex, double ey, double halfLength, double m,
            double inertia, double cAxPerLength, double cLatPerLength) {
        massBlock(i, cx, cy, m, inertia);
        double nx = -ey;
        double ny = ex;
        double l = 2 * halfLength;
        double g = halfLength / Math.sqrt(3);
        int r = ROWS * i;
        row(r, cx, cy, ex, ey, 0, cAxPerLength * l);
        row(r + 1, cx, cy, ex, ey, 0, 0);
        row(r + 2, cx + g * ex, cy + g * ey, nx, ny, 0, cLatPerLength * l / 2);
        row(r + 3, cx - g * ex, cy - g * ey, nx, ny, 0, cLatPerLength * l / 2);
    }

    private void massBlock(int i, double cx, double cy, double m, double inertia) {
        int o = 6 * i;
        mass[o] = inertia + m * (cx * cx + cy * cy);
        mass[o + 1] = -m * cy;
        mass[o + 2] = m * cx;
        mass[o + 3] = m;
        mass[o + 4] = 0;
        mass[o + 5] = m;
    }

    /** Row r through point p in direction d: Coulomb bound w (0 for none) and viscous coefficient c. */
    private void row(int r, double px, double py, double dx, double dy, double w, double c) {
        rowA[3 * r] = px * dy - py * dx;
        rowA[3 * r + 1] = dx;
        rowA[3 * r + 2] = dy;
        rowW[r] = w;
        rowC[r] = c;
    }

    /** Step length of the coming solve, s (set before {@link #setJoint}). */
    void setStep(double stepS) {
        this.h = stepS;
    }

    /** Body {@code i}'s twist at the end of the last step, (ω, velocity of the point at the reference). */
    void setPreviousTwist(int i, double omega, double vx, double vy) {
        tPrev[3 * i] = omega;
        tPrev[3 * i + 1] = vx;
        tPrev[3 * i + 2] = vy;
    }

    /**
     * Sets joint {@code k}: pivot (relative to the reference point), bend at the step start, muscle
     * drive, the bend sign σ (ω_{k+1} = ω_k − σ x_k) and whether to fit the damping exponentially.
     */
    void setJoint(int k, double px, double py, double sigma, double theta, double u, boolean fitted) {
        double[] s = chain.s();
        s[3 * k] = -sigma;
        s[3 * k + 1] = -sigma * py;
        s[3 * k + 2] = sigma * px;
        theta0[k] = theta;
        drive[k] = u;
        bFit[k] = fitted ? law.fittedDamping(h, law.stiffness(theta, u)) : law.damping();
    }

    /**
     * Minimises Φ starting from the given base twist and joint rates.
     *
     * @return false when the Newton system became singular
     */
    boolean solve(double w0, double vx0, double vy0, double[] rates) {
        System.arraycopy(rates, 0, x, 0, n - 1);
        tw[0] = w0;
        tw[1] = vx0;
        tw[2] = vy0;
        propagate(tw, x);
        double[] dT = chain.twist();
        double[] dX = chain.rate();
        int it = 0;
        lastConverged = false;
        while (it < maxIterations) {
            it++;
            // First iteration: minimise the quadratic of the last step's final pattern (an active-set
            // guess, usually right); later ones: plain Newton on the pattern at the iterate.
            boolean guess = it == 1 && havePattern;
            assemble(guess);
            if (!chain.solve()) {
                lastIterations = it;
                havePattern = false;
                return false;
            }
            if (guess) {
                // the guessed piece's minimiser lies on that piece: it is the exact minimiser of Φ
                classify(dT, dX);
                if (java.util.Arrays.equals(pattern, trialPattern)) {
                    for (int j = 0; j < 3 * n; j++) {
                        tw[j] += dT[j];
                    }
                    for (int k = 0; k < n - 1; k++) {
                        x[k] += dX[k];
                    }
                    lastConverged = true;
                    break;
                }
            }
            if (negligible(dT, dX)) {
                for (int j = 0; j < 3 * n; j++) {
                    tw[j] += dT[j];
                }
                for (int k = 0; k < n - 1; k++) {
                    x[k] += dX[k];
                }
                lastConverged = true;
                break;
            }
            double alpha = search(dT, dX);
            if (!(searchSlope0 < 0)) {
                if (guess) {
                    continue;
                }
                lastConverged = Double.isFinite(searchSlope0);
                break;
            }
            boolean same = false;
            if (alpha == 1) {
                classify(dT, dX);
                same = java.util.Arrays.equals(pattern, trialPattern);
            }
            for (int j = 0; j < 3 * n; j++) {
                tw[j] += alpha * dT[j];
            }
            for (int k = 0; k < n - 1; k++) {
                x[k] += alpha * dX[k];
            }
            if (same) {
                lastConverged = true;
                break;
            }
        }
        lastIterations = it;
        havePattern = lastConverged;
        return true;
    }

    /**
     * Exact line search: the minimiser over α ∈ [0, 1] of Φ(u + αΔ), from φ'(0), φ''(0⁺) and the
     * breakpoints where a friction row enters or leaves its rounded band or a joint changes piece.
     * Stores φ'(0) in {@link #searchSlope0}.
     */
    private double search(double[] dT, double[] dX) {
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
                double v = a0 * tw[q] + a1 * tw[q + 1] + a2 * tw[q + 2];
                double dv = a0 * d0 + a1 * d1 + a2 * d2;
                double hc = h * rowC[r];
                f += hc * v * dv;
                s += hc * dv * dv;
                double hw = h * rowW[r];
                if (hw == 0) {
                    continue;
                }
                f += hw * Math.max(-1, Math.min(1, v / eps)) * dv;
                double curv = hw / eps * dv * dv;
                boolean inBand = Math.abs(v) < eps || (v == eps && dv < 0) || (v == -eps && dv > 0);
                if (inBand) {
                    s += curv;
                }
                if (dv != 0) {
                    double lo = (-eps - v) / dv;
                    double hi = (eps - v) / dv;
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
        for (int k = 0; k < n - 1; k++) {
            double th = theta0[k] + h * x[k];
            double dth = h * dX[k];
            double u = drive[k];
            int piece = law.piece(th);
            if (dth > 0 && piece < breaks && th == law.breakpoint(piece)) {
                piece++;
            }
            f += h * (-law.torque(th, u) + bFit[k] * x[k]) * dX[k];
            s += h * (h * law.stiffnessOnPiece(u, piece) + bFit[k]) * dX[k] * dX[k];
            if (dth != 0) {
                double scale = h * h * dX[k] * dX[k];
                for (int b = 0; b < breaks; b++) {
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

    /** Twists of all bodies from the base twist in t[0..2] and the joint rates. */
    private void propagate(double[] t, double[] rates) {
        double[] s = chain.s();
        for (int k = 0; k < n - 1; k++) {
            for (int c = 0; c < 3; c++) {
                t[3 * k + 3 + c] = t[3 * k + c] + s[3 * k + c] * rates[k];
            }
        }
    }

    /**
     * Gradient (as −f, −c) and Hessian (D, g) at the iterate of the quadratic piece of Φ that holds
     * it, or, with {@code keepPattern}, of the piece recorded in {@link #pattern} (extended beyond its
     * borders), into the chain solver; records the pattern used.
     */
    private void assemble(boolean keepPattern) {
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
            System.arraycopy(mass, o, d, o, 6);
            for (int r = ROWS * i; r < ROWS * i + ROWS; r++) {
                double a0 = rowA[3 * r];
                double a1 = rowA[3 * r + 1];
                double a2 = rowA[3 * r + 2];
                double v = a0 * t0 + a1 * t1 + a2 * t2;
                double hw = h * rowW[r];
                double hc = h * rowC[r];
                double force = hc * v;
                addCurvature(d, o, hc, a0, a1, a2);
                int piece = hw == 0 ? 1 : keepPattern ? pattern[r] : v >= eps ? 2 : v <= -eps ? 0 : 1;
                pattern[r] = (byte) piece;
                if (piece == 2 && hw > 0) {
                    force += hw;
                } else if (piece == 0) {
                    force -= hw;
                } else if (hw > 0) {
                    force += hw * v / eps;
                    addCurvature(d, o, hw / eps, a0, a1, a2);
                }
                g0 += force * a0;
                g1 += force * a1;
                g2 += force * a2;
            }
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
            c[k] = -h * (-law.torqueOnPiece(th, drive[k], piece) + bFit[k] * x[k]);
            g[k] = h * (h * law.stiffnessOnPiece(drive[k], piece) + bFit[k]);
        }
    }

    private static void addCurvature(double[] d, int o, double k, double a0, double a1, double a2) {
        if (k == 0) {
            return;
        }
        d[o] += k * a0 * a0;
        d[o + 1] += k * a0 * a1;
        d[o + 2] += k * a0 * a2;
        d[o + 3] += k * a1 * a1;
        d[o + 4] += k * a1 * a2;
        d[o + 5] += k * a2 * a2;
    }

    /** Records in {@link #trialPattern} the pattern (row bands, joint pieces) at u + Δ. */
    private void classify(double[] dT, double[] dX) {
        for (int i = 0; i < n; i++) {
            int q = 3 * i;
            double t0 = tw[q] + dT[q];
            double t1 = tw[q + 1] + dT[q + 1];
            double t2 = tw[q + 2] + dT[q + 2];
            for (int r = ROWS * i; r < ROWS * i + ROWS; r++) {
                double v = rowA[3 * r] * t0 + rowA[3 * r + 1] * t1 + rowA[3 * r + 2] * t2;
                trialPattern[r] = (byte) (rowW[r] == 0 || Math.abs(v) < eps ? 1 : v > 0 ? 2 : 0);
            }
        }
        int base = ROWS * n;
        for (int k = 0; k < n - 1; k++) {
            trialPattern[base + k] = (byte) law.piece(theta0[k] + h * (x[k] + dX[k]));
        }
    }

    /** Twist of body {@code i} at the solution, component c (0 = ω, 1 = v_x, 2 = v_y at the reference). */
    double twist(int i, int c) {
        return tw[3 * i + c];
    }

    /** Rate of joint k at the solution, rad/s. */
    double rate(int k) {
        return x[k];
    }

    /** Line searches since construction (diagnostics). */
    long searches() {
        return searches;
    }

    /**
     * Whether a Newton step is below round-off: it moves no joint angle by more than
     * {@value #ROUND_OFF_RAD} rad over the step and changes no twist component by more than 10⁻¹²
     * of the largest one (or 10⁻¹⁵ m/s or rad/s, when the body is all but still). The iterate is
     * then the minimiser to working precision, though the line search
     * may keep finding a breakpoint inside such a step (measured: a straight worm coasting along its
     * axis in water, joints at θ = 0 where two pieces meet, steps of 10⁻³⁷ rad and 10⁻¹⁵ of the
     * twist, repeated until the iteration cap; a swimming worm in water, a joint at a breakpoint
     * flipping between two pieces with steps of 10⁻¹⁸ rad).
     */
    private boolean negligible(double[] dT, double[] dX) {
        for (int k = 0; k < n - 1; k++) {
            if (Math.abs(h * dX[k]) > ROUND_OFF_RAD) {
                return false;
            }
        }
        double scale = 0;
        for (int j = 0; j < 3 * n; j++) {
            scale = Math.max(scale, Math.abs(tw[j]));
        }
        for (int j = 0; j < 3 * n; j++) {
            if (Math.abs(dT[j]) > 1e-12 * scale + 1e-15) {
                return false;
            }
        }
        return true;
    }

    /** Newton iterations taken by the last solve. */
    int lastIterations() {
        return lastIterations;
    }

    /** Whether the last solve ended on an unchanged pattern with a full step (the exact minimiser). */
    boolean lastConverged() {
        return lastConverged;
    }
}
