package org.wormsim.features;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.wormsim.io.ModelConfigs;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * A worm of length L sliding without slip along the fixed sine track y = A sin(2πx/λx), head
 * first toward +x at arc speed c. Its known answers: amplitude 2A/L, arc wavelength Λ/L (Λ the
 * arc length of one period), frequency c/Λ, forward speed along x c·λx/Λ.
 */
public final class SyntheticWorm {
    private final double length;
    private final double amp;
    private final double lambdaX;
    private final double arcPerPeriod;
    private final double arcSpeed;
    private final double[] tableX;
    private final double[] tableS;

    /**
     * @param length body length L, µm
     * @param amplitudePercent 2A/L · 100
     * @param wavelengthBodyLengths Λ/L
     * @param frequencyHz c/Λ
     */
    public SyntheticWorm(double length, double amplitudePercent, double wavelengthBodyLengths, double frequencyHz) {
        this.length = length;
        this.amp = amplitudePercent / 100 * length / 2;
        this.arcPerPeriod = wavelengthBodyLengths * length;
        double lo = 1e-6;
        double hi = arcPerPeriod;
        for (int i = 0; i < 100; i++) {
            double mid = 0.5 * (lo + hi);
            if (arc(mid, mid) < arcPerPeriod) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        this.lambdaX = 0.5 * (lo + hi);
        this.arcSpeed = frequencyHz * arcPerPeriod;
        int m = 200_000;
        double xMax = 20 * length;
        tableX = new double[m + 1];
        tableS = new double[m + 1];
        for (int i = 1; i <= m; i++) {
            tableX[i] = xMax * i / m;
            tableS[i] = tableS[i - 1] + seg(tableX[i - 1], tableX[i]);
        }
    }

    /** Progression speed along x, µm/s. */
    public double forwardSpeed() {
        return arcSpeed * lambdaX / arcPerPeriod;
    }

    /** The Table 1 arc-length fractions of the 26 points. */
    public static double[] table1() {
        return ModelConfigs.defaults().body().pointFractions();
    }

    /** N+1 uniform fractions. */
    public static double[] uniform(int n) {
        double[] f = new double[n + 1];
        for (int i = 0; i <= n; i++) {
            f[i] = (double) i / n;
        }
        return f;
    }

    /** The spine at time t, points at arc fractions {@code fractions} from the head. */
    public Spine at(double t, double[] fractions) {
        double tail = 2 * length + arcSpeed * t;
        double[] xy = new double[2 * fractions.length];
        for (int i = 0; i < fractions.length; i++) {
            double x = xAtArc(tail + length * (1 - fractions[i]));
            xy[2 * i] = x;
            xy[2 * i + 1] = amp * Math.sin(2 * Math.PI * x / lambdaX);
        }
        return Spine.of(xy);
    }

    /** Frames 0 … count−1 at {@code fps}. */
    public SkeletonSeries series(double fps, int count, double[] fractions) {
        List<SkeletonFrame> frames = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            frames.add(SkeletonFrame.ok(i, i / fps, at(i / fps, fractions)));
        }
        return new SkeletonSeries(LengthUnit.UM, fractions.length, fps, "test", Map.of(), frames);
    }

    private double xAtArc(double s) {
        int lo = 0;
        int hi = tableS.length - 1;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (tableS[mid] <= s) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        double u = (s - tableS[lo]) / (tableS[hi] - tableS[lo]);
        return tableX[lo] + u * (tableX[hi] - tableX[lo]);
    }

    private double arc(double lx, double toX) {
        int m = 4000;
        double s = 0;
        for (int i = 0; i < m; i++) {
            double x0 = toX * i / m;
            double x1 = toX * (i + 1) / m;
            s += Math.hypot(x1 - x0, amp * (Math.sin(2 * Math.PI * x1 / lx) - Math.sin(2 * Math.PI * x0 / lx)));
        }
        return s;
    }

    private double seg(double x0, double x1) {
        return Math.hypot(x1 - x0, amp * (Math.sin(2 * Math.PI * x1 / lambdaX) - Math.sin(2 * Math.PI * x0 / lambdaX)));
    }
}
