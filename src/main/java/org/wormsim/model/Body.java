package org.wormsim.model;

import java.util.List;
import org.wormsim.base.ConfigException;

/**
 * The worm's body: segments S1 (head) … SN (tail) in a chain and the total mass. Segment mass is
 * m_i = W v_i / Σv with v_i = 4 r_i² l_i (docs/MODEL.md §1).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param massKg total body mass W, kg
 * @param segments segments head first, at least 3
 */
public record Body(double massKg, List<Segment> segments) {
    /** Most segments a body may have. */
    public static final int MAX_SEGMENTS = 200;

    public Body {
        Check.range("massKg", massKg, 1e-12, 1e-6, "a nematode: from 1 ng, below an L1 larva, to 1 mg");
        segments = Check.present("segments", segments);
        if (segments.size() < 3 || segments.size() > MAX_SEGMENTS) {
            throw new ConfigException("segments", "needs 3 to " + MAX_SEGMENTS
                    + " segments (a rigid body each; more is finer than any tracker resolves), got " + segments.size());
        }
    }

    public int segmentCount() {
        return segments.size();
    }

    public int jointCount() {
        return segments.size() - 1;
    }

    public Segment segment(int i) {
        return segments.get(i);
    }

    /** Body length, the sum of segment lengths, µm. */
    public double lengthUm() {
        double s = 0;
        for (Segment g : segments) {
            s += g.lengthUm();
        }
        return s;
    }

    /** Sum of segment volumes Σv, µm³. */
    public double volumeUm3() {
        double s = 0;
        for (Segment g : segments) {
            s += g.volumeUm3();
        }
        return s;
    }

    /** Mass of segment {@code i} (0-based), kg. */
    public double segmentMassKg(int i) {
        return massKg * segments.get(i).volumeUm3() / volumeUm3();
    }

    /** Distance of joint {@code k} (0-based, joining segments k and k+1) from the head tip, µm. */
    public double jointPositionUm(int k) {
        double s = 0;
        for (int i = 0; i <= k; i++) {
            s += segments.get(i).lengthUm();
        }
        return s;
    }

    /** Arc-length fractions 0 … 1 of the N+1 skeleton points (head tip, joints, tail tip). */
    public double[] pointFractions() {
        double[] f = new double[segments.size() + 1];
        double total = lengthUm();
        double s = 0;
        for (int i = 0; i < segments.size(); i++) {
            s += segments.get(i).lengthUm();
            f[i + 1] = s / total;
        }
        f[segments.size()] = 1.0;
        return f;
    }
}
