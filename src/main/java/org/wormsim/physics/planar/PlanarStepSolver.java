package org.wormsim.physics.planar;

/**
 * Minimises the convex objective Φ of one implicit (backward-Euler) step of the planar worm
 * ({@link PlanarStepObjective}; Kane, Marsden, Ortiz &amp; West 2000) over u = (t_0, x_1 … x_{n−1}),
 * the base twist and the joint rates. Φ is C¹ and piecewise quadratic; Newton's method with an exact
 * line search on the piecewise-linear derivative ({@link BreakpointLineSearch}) terminates when the
 * active pattern (which rows stick, which linear piece each joint is on) stops changing and the full
 * step is taken: the minimiser of that piece is then the exact minimiser. Before it, up to
 * {@value #GUESSES} active-set guesses (a primal-dual active-set step, as in Hintermüller, Ito &amp;
 * Kunisch 2002) minimise a piece's quadratic directly: first the last step's final pattern, then the
 * pattern at that minimiser, with a friction row whose sliding reversed taken as sticking. When no
 * guess holds, Newton starts from the minimiser of the guess whose pattern it changed in the fewest
 * entries (more guesses, or a line search along a guess, measured slower: such steps can cycle when
 * many rows change at once). Most such steps follow a jump of the muscle drive (a tick of the clock
 * CPG moves every joint's drive at once), where the second guess is often the worse start: starting
 * from the better one cut the paper worm's line searches from 0.51 to 0.39 a step ({@code
 * PlanarProbe 2.5 40 6.6}, PHYSICS.md §8.2). The Newton system is solved in O(n) by {@link ChainSolver}.
 */
final class PlanarStepSolver {
    /** A joint-angle change this small over a step is round-off (10⁻¹⁰ of the pressure's ε). */
    private static final double ROUND_OFF_RAD = 1e-12;
    /** Active-set guesses before the damped Newton iteration takes over. */
    private static final int GUESSES = 2;
    private final int n;
    private final int maxIterations;
    private final PlanarBodyRows rows;
    private final PlanarStepObjective phi;
    private final ChainSolver chain;
    /** Iterate: twists (3 per body) and joint rates. */
    private final double[] tw;
    private final double[] x;
    private final byte[] pattern;
    private final byte[] trialPattern;
    /** The step from the iterate to the guess minimiser Newton starts from when no guess holds. */
    private final double[] startT;
    private final double[] startX;
    private int lastIterations;
    private boolean havePattern;
    private boolean lastConverged;

    /**
     * @param bodies number of segments
     * @param stepS step h, s
     * @param frictionSmoothing ε, m/s: width of the rounded Coulomb kink
     * @param maxIterations Newton iteration cap
     */
    PlanarStepSolver(int bodies, double stepS, double frictionSmoothing, int maxIterations, PlanarJointLaw law) {
        this.n = bodies;
        this.maxIterations = maxIterations;
        this.rows = new PlanarBodyRows(bodies, frictionSmoothing);
        this.phi = new PlanarStepObjective(bodies, stepS, frictionSmoothing, law, rows);
        this.chain = new ChainSolver(bodies);
        tw = new double[3 * bodies];
        x = new double[bodies - 1];
        pattern = new byte[phi.patternLength()];
        trialPattern = new byte[pattern.length];
        startT = new double[3 * bodies];
        startX = new double[bodies - 1];
    }

    /** Sets body {@code i}'s mass block and Coulomb friction rows ({@link PlanarBodyRows#setBody}). */
    void setBody(int i, double cx, double cy, double ex, double ey, double halfLength, double radius,
            double m, double inertia, double normalPerCorner, double muAx, double muLat) {
        rows.setBody(i, cx, cy, ex, ey, halfLength, radius, m, inertia, normalPerCorner, muAx, muLat);
    }

    /** Sets body {@code i}'s mass block and viscous drag rows ({@link PlanarBodyRows#setBodyViscous}). */
    void setBodyViscous(int i, double cx, double cy, double ex, double ey, double halfLength, double m,
            double inertia, double cAxPerLength, double cLatPerLength) {
        rows.setBodyViscous(i, cx, cy, ex, ey, halfLength, m, inertia, cAxPerLength, cLatPerLength);
    }

    /** Step length of the coming solve, s (set before {@link #setJoint}). */
    void setStep(double stepS) {
        phi.setStep(stepS);
    }

    /** Body {@code i}'s twist at the end of the last step, (ω, velocity of the point at the reference). */
    void setPreviousTwist(int i, double omega, double vx, double vy) {
        rows.setPreviousTwist(i, omega, vx, vy);
    }

    /**
     * Sets joint {@code k}: pivot (relative to the reference point), bend at the step start, muscle
     * drive, the bend sign σ (ω_{k+1} = ω_k − σ x_k) and whether to fit the damping exponentially.
     */
    void setJoint(int k, double px, double py, double sigma, double theta, double u, double extraDamping,
            boolean fitted) {
        double[] s = chain.s();
        s[3 * k] = -sigma;
        s[3 * k + 1] = -sigma * py;
        s[3 * k + 2] = sigma * px;
        phi.setJoint(k, theta, u, extraDamping, fitted);
    }

    /** Servo on joint {@code k} ({@link PlanarStepObjective#setServo}); stiffness 0 removes it. */
    void setServo(int k, double stiffness, double targetRad) {
        phi.setServo(k, stiffness, targetRad);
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
        phi.prepare();
        double[] dT = chain.twist();
        double[] dX = chain.rate();
        int it = 0;
        lastConverged = false;
        // Active-set guesses. Each minimises a fixed quadratic (the piece extended beyond its borders),
        // whatever the iterate; a piece whose minimiser lies on it gives the exact minimiser of Φ.
        int fewestChanged = Integer.MAX_VALUE;
        for (int guess = 0; havePattern && guess < GUESSES && it < maxIterations; guess++) {
            it++;
            phi.assemble(tw, x, true, pattern, chain);
            if (!chain.solve()) {
                return singular(it);
            }
            if (patternHolds(dT, dX) || negligible(dT, dX)) {
                takeFullStep(dT, dX);
                return converged(it);
            }
            int changed = changedEntries();
            if (changed < fewestChanged) {
                fewestChanged = changed;
                System.arraycopy(dT, 0, startT, 0, dT.length);
                System.arraycopy(dX, 0, startX, 0, dX.length);
            }
            if (guess == GUESSES - 1) {
                takeFullStep(startT, startX);
            } else {
                nextGuess();
            }
        }
        // Damped Newton (from the last guess's minimiser when guesses were made): the pattern at the
        // iterate, an exact line search.
        while (it < maxIterations) {
            it++;
            phi.assemble(tw, x, false, pattern, chain);
            if (!chain.solve()) {
                return singular(it);
            }
            if (negligible(dT, dX)) {
                takeFullStep(dT, dX);
                return converged(it);
            }
            double alpha = phi.search(tw, x, dT, dX, pattern, chain);
            double slope0 = phi.slope0();
            if (!(slope0 < 0)) {
                lastConverged = Double.isFinite(slope0);
                break;
            }
            boolean same = alpha == 1 && patternHolds(dT, dX);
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
     * The next active-set guess: the pattern at the last guess's minimiser, except that a friction
     * row whose sliding direction reversed is taken as sticking (its band): for a row on its own, a
     * minimiser that slides it the other way means the answer lies between, where it sticks.
     */
    private void nextGuess() {
        int rowCount = phi.rowCount();
        for (int r = 0; r < rowCount; r++) {
            byte was = pattern[r];
            byte now = trialPattern[r];
            pattern[r] = was != 1 && now != 1 && was != now ? 1 : now;
        }
        System.arraycopy(trialPattern, rowCount, pattern, rowCount, pattern.length - rowCount);
    }

    /** Entries in which the pattern at the last guess's minimiser differs from the guess. */
    private int changedEntries() {
        int changed = 0;
        for (int r = 0; r < pattern.length; r++) {
            changed += pattern[r] != trialPattern[r] ? 1 : 0;
        }
        return changed;
    }

    private boolean singular(int iterations) {
        lastIterations = iterations;
        havePattern = false;
        return false;
    }

    private boolean converged(int iterations) {
        lastIterations = iterations;
        lastConverged = true;
        havePattern = true;
        return true;
    }

    /** Whether the pattern at u + Δ is the one the Newton system was assembled on. */
    private boolean patternHolds(double[] dT, double[] dX) {
        phi.classify(tw, x, dT, dX, trialPattern);
        return java.util.Arrays.equals(pattern, trialPattern);
    }

    /** u += Δ. */
    private void takeFullStep(double[] dT, double[] dX) {
        for (int j = 0; j < 3 * n; j++) {
            tw[j] += dT[j];
        }
        for (int k = 0; k < n - 1; k++) {
            x[k] += dX[k];
        }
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
        return phi.searches();
    }

    /**
     * Whether a Newton step is below round-off: it moves no joint angle by more than
     * {@value #ROUND_OFF_RAD} rad over the step and changes no twist component by more than 10⁻¹²
     * of the largest one (or 10⁻¹⁵ m/s or rad/s, when the body is all but still). The iterate is
     * then the minimiser to working precision, though the line search may keep finding a breakpoint
     * inside such a step: a joint lying on a breakpoint of its law (such as θ = 0, where two pieces
     * meet) can flip between the two pieces with steps of round-off size until the iteration cap.
     */
    private boolean negligible(double[] dT, double[] dX) {
        double h = phi.step();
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
