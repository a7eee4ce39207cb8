package org.wormsim.physics;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import org.wormsim.control.CpgController;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * Runs a worm engine under the CPG and measures its gait from frames of the 26 skeleton points:
 * <ul>
 * <li>forward speed: displacement of the point centroid (mean of the 26 points) between frames,
 * projected on the head direction (principal axis of the points, signed toward the head tip),
 * summed and divided by the measured time, µm/s;</li>
 * <li>amplitude: width of the points across their principal axis divided by the body length,
 * averaged over frames, %;</li>
 * <li>mean |θ_dv| of each joint over frames, rad;</li>
 * <li>body-wave frequency: upward zero crossings of θ_dv at joints 4–16, (count − 1)/(span), averaged, Hz.</li>
 * </ul>
 * Frames before {@code warmupS} are skipped. Wall time covers controller + physics steps only.
 */
final class GaitMeasurement {
    record Gait(double speedUmPerS, double amplitudePct, double[] meanBend, double frequencyHz,
            double simS, double wallS, double headingChangeRad, double cpuS) {
        double realTimeFactor() {
            return simS / wallS;
        }

        String summary() {
            StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                    "speed %.2f um/s  amplitude %.2f %%  freq %.3f Hz  %.0fx real time (%.1f s in %.2f s wall, %.2f s thread CPU incl. frames: %.0fx)%n  mean|bend|:",
                    speedUmPerS, amplitudePct, frequencyHz, realTimeFactor(), simS, wallS, cpuS, simS / cpuS));
            for (int k = 0; k < meanBend.length; k++) {
                b.append(String.format(Locale.ROOT, " %.4f", meanBend[k]));
            }
            return b.toString();
        }
    }

    private GaitMeasurement() {
    }

    static Gait run(WormConfig config, Function<WormConfig, WormPhysics> engine, double seconds, double warmupS,
            double frameS) {
        int spc = config.numerics().stepsPerControl();
        double h = config.numerics().stepS();
        long total = Math.round(seconds / h);
        long frameEvery = Math.max(1, Math.round(frameS / h));
        double lengthUm = config.body().lengthUm();
        List<BodyState> frames = new ArrayList<>();
        CpgController cpg = new CpgController(config.cpg());
        long wallNs = 0;
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        long cpu0 = mx.getCurrentThreadCpuTime();
        try (WormPhysics worm = engine.apply(config)) {
            MuscleActivations a = null;
            for (long s = 0; s < total; s++) {
                long t0 = System.nanoTime();
                if (s % spc == 0) {
                    a = cpg.update(worm.timeS(), null);
                }
                worm.step(a);
                wallNs += System.nanoTime() - t0;
                if ((s + 1) % frameEvery == 0 && worm.timeS() >= warmupS - 1e-9) {
                    frames.add(worm.snapshot());
                }
            }
        }
        double cpuS = (mx.getCurrentThreadCpuTime() - cpu0) * 1e-9;
        Gait g = measure(frames, lengthUm, seconds, wallNs * 1e-9);
        return new Gait(g.speedUmPerS(), g.amplitudePct(), g.meanBend(), g.frequencyHz(), seconds, g.wallS(),
                g.headingChangeRad(), cpuS);
    }

    static Gait measure(List<BodyState> frames, double lengthUm, double simS, double wallS) {
        int joints = frames.get(0).jointCount();
        double[] bend = new double[joints];
        double forward = 0;
        double amp = 0;
        double[] prevC = null;
        double[] firstAxis = null;
        double[] lastAxis = null;
        for (BodyState f : frames) {
            double[] xy = f.planarPointsUm();
            double[] c = centroid(xy);
            double[] axis = headAxis(xy, c);
            if (prevC != null) {
                forward += (c[0] - prevC[0]) * lastAxis[0] + (c[1] - prevC[1]) * lastAxis[1];
            }
            if (firstAxis == null) {
                firstAxis = axis;
            }
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int i = 0; i < xy.length / 2; i++) {
                double w = -(xy[2 * i] - c[0]) * axis[1] + (xy[2 * i + 1] - c[1]) * axis[0];
                lo = Math.min(lo, w);
                hi = Math.max(hi, w);
            }
            amp += (hi - lo) / lengthUm;
            for (int k = 0; k < joints; k++) {
                bend[k] += Math.abs(f.dvAngle(k));
            }
            prevC = c;
            lastAxis = axis;
        }
        int m = frames.size();
        for (int k = 0; k < joints; k++) {
            bend[k] /= m;
        }
        double span = frames.get(m - 1).timeS() - frames.get(0).timeS();
        double heading = Math.atan2(firstAxis[0] * lastAxis[1] - firstAxis[1] * lastAxis[0],
                firstAxis[0] * lastAxis[0] + firstAxis[1] * lastAxis[1]);
        return new Gait(forward / span, 100 * amp / m, bend, frequency(frames), simS, wallS, heading, Double.NaN);
    }

    private static double frequency(List<BodyState> frames) {
        double sum = 0;
        int count = 0;
        for (int k = 3; k < Math.min(16, frames.get(0).jointCount()); k++) {
            double first = Double.NaN;
            double last = Double.NaN;
            int ups = 0;
            for (int i = 1; i < frames.size(); i++) {
                double a = frames.get(i - 1).dvAngle(k);
                double b = frames.get(i).dvAngle(k);
                if (a < 0 && b >= 0) {
                    double t = frames.get(i - 1).timeS()
                            + (frames.get(i).timeS() - frames.get(i - 1).timeS()) * (-a / (b - a));
                    if (ups == 0) {
                        first = t;
                    }
                    last = t;
                    ups++;
                }
            }
            if (ups >= 2) {
                sum += (ups - 1) / (last - first);
                count++;
            }
        }
        return count == 0 ? 0 : sum / count;
    }

    private static double[] centroid(double[] xy) {
        double x = 0;
        double y = 0;
        int m = xy.length / 2;
        for (int i = 0; i < m; i++) {
            x += xy[2 * i];
            y += xy[2 * i + 1];
        }
        return new double[] {x / m, y / m};
    }

    /** Principal axis of the points (largest eigenvector of their covariance), signed toward the head tip. */
    private static double[] headAxis(double[] xy, double[] c) {
        double sxx = 0;
        double sxy = 0;
        double syy = 0;
        for (int i = 0; i < xy.length / 2; i++) {
            double dx = xy[2 * i] - c[0];
            double dy = xy[2 * i + 1] - c[1];
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
        }
        double ang = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double ax = Math.cos(ang);
        double ay = Math.sin(ang);
        if ((xy[0] - c[0]) * ax + (xy[1] - c[1]) * ay < 0) {
            ax = -ax;
            ay = -ay;
        }
        return new double[] {ax, ay};
    }
}
