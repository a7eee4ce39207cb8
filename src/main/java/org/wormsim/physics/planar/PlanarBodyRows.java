package org.wormsim.physics.planar;

/**
 * The per-body data of one planar step for {@link PlanarStepObjective}: each body's mass block
 * (about the step's reference point) and its twist at the end of the last step, and its friction or
 * drag rows. A row r maps a body's twist t = (ω, v at the reference) to a sliding speed a_rᵀ t, with
 * a Coulomb bound w_r (N) or a viscous coefficient c_r (N·s/m), never both. The corners of a box are
 * merged exactly: two corners at the same axial position share one lateral velocity, and the two at
 * the same side share one axial velocity, so 4 corners carrying N each give 2 axial rows (at ±r,
 * bound 2μ_ax N) and 2 lateral rows (at ±l/2, bound 2μ_lat N). The arrays are shared with the
 * objective, which reads them in its hot loops.
 */
final class PlanarBodyRows {
    /** Friction or drag rows per body. */
    static final int ROWS = 4;
    private final double eps;
    private final double[] rowA;
    private final double[] rowW;
    private final double[] rowC;
    /** Per row, for the coming solve ({@link #prepare}): h·w_r and h·w_r/ε, the band's curvature. */
    private final double[] rowHw;
    private final double[] rowK;
    private final double[] mass;
    private final double[] tPrev;

    /**
     * @param bodies number of segments
     * @param frictionSmoothing ε, m/s: width of the rounded Coulomb kink
     */
    PlanarBodyRows(int bodies, double frictionSmoothing) {
        eps = frictionSmoothing;
        rowA = new double[3 * ROWS * bodies];
        rowW = new double[ROWS * bodies];
        rowC = new double[ROWS * bodies];
        rowHw = new double[ROWS * bodies];
        rowK = new double[ROWS * bodies];
        mass = new double[6 * bodies];
        tPrev = new double[3 * bodies];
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

    /** Row r through point p in direction d: Coulomb bound w or viscous coefficient c (the other 0). */
    private void row(int r, double px, double py, double dx, double dy, double w, double c) {
        if (w != 0 && c != 0) {
            throw new IllegalArgumentException("a row is Coulomb or viscous, got w = " + w + ", c = " + c);
        }
        rowA[3 * r] = px * dy - py * dx;
        rowA[3 * r + 1] = dx;
        rowA[3 * r + 2] = dy;
        rowW[r] = w;
        rowC[r] = c;
    }

    /** Scales the rows' Coulomb bounds by the step {@code h} (s) of the coming solve, after every body is set. */
    void prepare(double h) {
        for (int r = 0; r < rowW.length; r++) {
            rowHw[r] = h * rowW[r];
            rowK[r] = rowHw[r] / eps;
        }
    }

    /** Body {@code i}'s twist at the end of the last step, (ω, velocity of the point at the reference). */
    void setPreviousTwist(int i, double omega, double vx, double vy) {
        tPrev[3 * i] = omega;
        tPrev[3 * i + 1] = vx;
        tPrev[3 * i + 2] = vy;
    }

    /** Per row, its twist-to-speed map a_r (3 entries: the lever and the direction). */
    double[] directions() {
        return rowA;
    }

    /** Per row, its Coulomb bound w_r, N (0 for a viscous row). */
    double[] bounds() {
        return rowW;
    }

    /** Per row, its viscous coefficient c_r, N·s/m (0 for a Coulomb row). */
    double[] drags() {
        return rowC;
    }

    /** Per row, h·w_r of the coming solve ({@link #prepare}). */
    double[] stepBounds() {
        return rowHw;
    }

    /** Per row, h·w_r/ε of the coming solve: the curvature of the rounded band ({@link #prepare}). */
    double[] bandCurvatures() {
        return rowK;
    }

    /** Per body, its mass block about the reference point (the 6 entries of a symmetric 3×3). */
    double[] mass() {
        return mass;
    }

    /** Per body, its twist at the end of the last step. */
    double[] previousTwists() {
        return tPrev;
    }
}
