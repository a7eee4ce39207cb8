package org.wormsim.analyzer;

import java.util.ArrayList;
import java.util.List;
import org.bytedeco.javacpp.FloatPointer;
import org.bytedeco.javacpp.PointerScope;
import org.bytedeco.opencv.global.opencv_core;
import org.bytedeco.opencv.global.opencv_imgproc;
import org.bytedeco.opencv.opencv_core.Mat;
import org.hipparchus.exception.MathIllegalStateException;
import org.hipparchus.optim.ConvergenceChecker;
import org.hipparchus.optim.nonlinear.vector.leastsquares.LeastSquaresBuilder;
import org.hipparchus.optim.nonlinear.vector.leastsquares.LeastSquaresProblem;
import org.hipparchus.optim.nonlinear.vector.leastsquares.LeastSquaresOptimizer;
import org.hipparchus.optim.nonlinear.vector.leastsquares.LevenbergMarquardtOptimizer;
import org.wormsim.base.BinaryImage;

/**
 * Fits a worm's centre line to a silhouette the skeleton path cannot resolve (a coil, the head on
 * the body, a self-crossing): the chain of {@link PoseModel}, with this worm's length and
 * half-width profile, started from a neighbouring frame's pose, moved by Levenberg–Marquardt
 * (Hipparchus) until it lies on the silhouette's centre and its drawn body covers the worm's own
 * pixels. A closed coil has many local minima (the chain slid part of a segment round it fits
 * almost as well), so the fit may be run from several starts, all judged by the same model (its
 * curvature prior is the first start's), and the least-cost pose kept. The
 * silhouette's signed distance comes from two OpenCV distance transforms; the verdict from the
 * fitted body drawn with OpenCV (discs at the nodes, quadrilaterals between them) against the
 * worm's pixels, each compared with a one-pixel margin ({@link DrawnBody#residual}). No I/O, no state
 * between calls.
 */
public final class PoseFit {
    /** Border of background added round the silhouette, beyond the widest half-width, px. */
    private static final int PAD_PX = 4;
    /** Worm pixels sampled for the coverage residuals, about. */
    private static final int COVER_SAMPLES = 150;
    /** Evaluations an iteration at most, on average (LM evaluates again for each rejected step). */
    private static final int EVALUATIONS_PER_ITERATION = 20;
    private static final LeastSquaresOptimizer LM = new LevenbergMarquardtOptimizer()
            .withCostRelativeTolerance(1e-4).withParameterRelativeTolerance(1e-4).withOrthoTolerance(1e-8);
    private final Settings settings;

    /**
     * @param segments N, the chain's segments
     * @param smoothWeight weight of the change of curvature along the body
     * @param priorWeight weight of the change of curvature from the starting pose
     * @param lengthWeight weight of the length against the worm's
     * @param maxIterations Levenberg–Marquardt iterations at most
     * @param retryResidual a pose whose residual exceeds this is fitted again, from the same starts,
     *     on the sealed silhouette ({@link DrawnBody#sealed}), and the one of lower residual kept
     */
    public record Settings(int segments, double smoothWeight, double priorWeight, double lengthWeight, int maxIterations,
            double retryResidual) {
        public Settings {
            if (segments < 4 || segments > 200 || !(smoothWeight >= 0) || !(priorWeight >= 0) || !(lengthWeight >= 0)
                    || maxIterations < 1 || !(retryResidual > 0)) {
                throw new IllegalArgumentException("pose fit: need 4–200 segments, weights >= 0, iterations >= 1 and a"
                        + " retry residual > 0");
            }
        }

        /** The defaults the analyzer uses, with {@code retryResidual} (the residual above which a fit is rejected). */
        public static Settings standard(double retryResidual) {
            return new Settings(24, 0.3, 0.15, 0.5, 40, retryResidual);
        }

        /** The defaults, retrying above the analyzer's default limit of 0.2. */
        public static Settings standard() {
            return standard(0.2);
        }
    }

    /**
     * The worm's body as its clean frames show it.
     *
     * @param lengthPx centre-line length, px
     * @param halfWidthsPx distance from the centre line to the background at evenly spaced arc
     *     fractions 0 … 1, px (at least 2 samples)
     */
    public record Body(double lengthPx, double[] halfWidthsPx) {
        public Body {
            if (!(lengthPx > 0) || halfWidthsPx.length < 2) {
                throw new IllegalArgumentException("need a length > 0 and at least two half-widths");
            }
            halfWidthsPx = halfWidthsPx.clone();
        }

        @Override
        public double[] halfWidthsPx() {
            return halfWidthsPx.clone();
        }

        /** The largest of the half-widths, px. */
        public double largestHalfWidthPx() {
            double most = 0;
            for (double v : halfWidthsPx) {
                most = Math.max(most, v);
            }
            return most;
        }
    }

    /**
     * @param nodesXY the fitted chain's N+1 nodes, {x_0, y_0, …}, in the silhouette's coordinates
     *     plus its origin (full-frame px)
     * @param residual worm pixels the drawn body leaves out plus drawn pixels on background, over
     *     the worm's pixels
     * @param silhouetteAreaPx pixels of the silhouette the verdict compares with: the frame's, with
     *     channels up to about the worm's half-width sealed and the holes they close filled ({@link
     *     #sealed})
     */
    public record Result(double[] nodesXY, double residual, int silhouetteAreaPx) {
        public Result {
            nodesXY = nodesXY.clone();
        }

        @Override
        public double[] nodesXY() {
            return nodesXY.clone();
        }
    }

    public PoseFit(Settings settings) {
        this.settings = settings;
    }

    public Settings settings() {
        return settings;
    }

    /**
     * The pose of the worm whose pixels are {@code mask}, placed at ({@code originX}, {@code
     * originY}), starting from {@code startXY} (N+1 nodes in the same coordinates as the result).
     */
    public Result apply(BinaryImage mask, double originX, double originY, double[] startXY, Body body) {
        return apply(mask, mask, originX, originY, startXY, body);
    }

    /**
     * The pose of the worm whose silhouette is {@code mask} and whose own pixels are {@code
     * bodyPixels} (the silhouette before its holes were filled, same size: a filled hole may be
     * agar, so the drawn body must cover only these, and may lie anywhere on the silhouette),
     * placed at ({@code originX}, {@code originY}); fitted from {@code startXY} (N+1 nodes in the
     * same coordinates as the result, whose curvature is the prior) and from each of {@code
     * otherStarts}, the least-cost pose kept.
     */
    public Result apply(BinaryImage mask, BinaryImage bodyPixels, double originX, double originY, double[] startXY,
            Body body, double[]... otherStarts) {
        if (bodyPixels.width() != mask.width() || bodyPixels.height() != mask.height()) {
            throw new IllegalArgumentException("the body pixels and the silhouette differ in size");
        }
        int n = settings.segments();
        for (double[] start : concat(startXY, otherStarts)) {
            if (start.length != 2 * (n + 1)) {
                throw new IllegalArgumentException("need " + (n + 1) + " start nodes, got " + start.length / 2);
            }
        }
        Widths wd = widths(body);
        double maxHw = wd.largestPx();
        double[] sdfHalf = wd.sdfHalf();
        int pad = wd.padPx();
        int w = mask.width() + 2 * pad;
        int h = mask.height() + 2 * pad;
        double ox = originX - pad;
        double oy = originY - pad;
        try (PointerScope scope = new PointerScope()) {
            Mat framed = DrawnBody.padded(mask, pad, w, h);
            Mat own = bodyPixels == mask ? framed : DrawnBody.padded(bodyPixels, pad, w, h);
            Mat m = DrawnBody.sealed(framed, maxHw);
            int area = opencv_core.countNonZero(own);
            int silhouette = opencv_core.countNonZero(m);
            int step = Math.max(1, (int) Math.round(Math.sqrt(area / (double) COVER_SAMPLES)));
            double[][] cover = coverSamples(bodyPixels, pad, step);
            double[] p0 = PoseModel.parameters(n, shifted(startXY, -ox, -oy));
            List<double[]> starts = new ArrayList<>(List.of(p0));
            for (double[] start : otherStarts) {
                starts.add(PoseModel.parameters(n, shifted(start, -ox, -oy)));
            }
            double[] best = best(signedDistance(framed, w, h), w, h, sdfHalf, cover, starts, body);
            double[] nodes = PoseModel.nodes(n, best);
            double residual = DrawnBody.residual(m, own, nodes, sdfHalf, area);
            if (residual > settings.retryResidual() && silhouette > opencv_core.countNonZero(framed)) {
                double[] again = PoseModel.nodes(n, best(signedDistance(m, w, h), w, h, sdfHalf, cover, starts, body));
                double r = DrawnBody.residual(m, own, again, sdfHalf, area);
                if (r < residual) {
                    nodes = again;
                    residual = r;
                }
            }
            for (int i = 0; i < nodes.length; i += 2) {
                nodes[i] += ox;
                nodes[i + 1] += oy;
            }
            return new Result(nodes, residual, silhouette);
        }
    }

    /**
     * The residual of the chain {@code nodesXY} (N+1 nodes, placed like {@link #apply}'s) drawn
     * with {@code body}'s half-widths, judged as {@link #apply} judges its fits: against the
     * sealed silhouette and the worm's own pixels.
     */
    public double residualOf(BinaryImage mask, BinaryImage bodyPixels, double originX, double originY, double[] nodesXY,
            Body body) {
        Widths wd = widths(body);
        int pad = wd.padPx();
        int w = mask.width() + 2 * pad;
        int h = mask.height() + 2 * pad;
        try (PointerScope scope = new PointerScope()) {
            Mat framed = DrawnBody.padded(mask, pad, w, h);
            Mat own = bodyPixels == mask ? framed : DrawnBody.padded(bodyPixels, pad, w, h);
            return DrawnBody.residual(DrawnBody.sealed(framed, wd.largestPx()), own,
                    shifted(nodesXY, pad - originX, pad - originY), wd.sdfHalf(), opencv_core.countNonZero(own));
        }
    }

    /**
     * The half-widths the chain is drawn with at its nodes, less the half pixel of the signed
     * distance; the largest half-width; the padding round the silhouette for it.
     */
    private record Widths(double[] sdfHalf, double largestPx, int padPx) {
    }

    private Widths widths(Body body) {
        int n = settings.segments();
        double[] hw = resample(body.halfWidthsPx(), n + 1);
        double maxHw = 0;
        double[] sdfHalf = new double[n + 1];
        for (int i = 0; i <= n; i++) {
            maxHw = Math.max(maxHw, hw[i]);
            sdfHalf[i] = Math.max(0, hw[i] - 0.5);
        }
        return new Widths(sdfHalf, maxHw, (int) Math.ceil(2 * maxHw) + PAD_PX);
    }

    /** The least-cost pose on the signed distance {@code sdf} from {@code starts} (the first one's curvature the prior). */
    private double[] best(float[] sdf, int w, int h, double[] sdfHalf, double[][] cover, List<double[]> starts, Body body) {
        int n = settings.segments();
        PoseModel model = new PoseModel(n, sdf, w, h, sdfHalf, cover[0], cover[1], starts.get(0), body.lengthPx(),
                new PoseModel.Weights(settings.smoothWeight(), settings.priorWeight(), settings.lengthWeight()));
        double[] best = optimum(model, starts.get(0));
        double bestCost = cost(model, best);
        for (double[] start : starts.subList(1, starts.size())) {
            double[] p = optimum(model, start);
            double c = cost(model, p);
            if (c < bestCost) {
                bestCost = c;
                best = p;
            }
        }
        return best;
    }

    /**
     * Levenberg–Marquardt from {@code p0}, stopped after the settings' iterations at the point it
     * has reached (not thrown away: each iteration lowered the cost). Should one iteration's
     * rejected steps pass {@value #EVALUATIONS_PER_ITERATION} evaluations an iteration in all, the
     * start is kept, and judged by its residual.
     */
    private double[] optimum(PoseModel model, double[] p0) {
        int max = settings.maxIterations();
        ConvergenceChecker<LeastSquaresProblem.Evaluation> enough = (iteration, previous, current) -> iteration >= max;
        try {
            return LM.optimize(new LeastSquaresBuilder().start(p0).model(model).target(new double[model.residualCount()])
                    .checker(enough).maxIterations(max + 1).maxEvaluations(EVALUATIONS_PER_ITERATION * max).build())
                    .getPoint().toArray();
        } catch (MathIllegalStateException e) {
            return p0;
        }
    }

    /** The model's sum of squared residuals at {@code p}. */
    private static double cost(PoseModel model, double[] p) {
        double sum = 0;
        for (double r : model.value(new org.hipparchus.linear.ArrayRealVector(p, false)).getFirst().toArray()) {
            sum += r * r;
        }
        return sum;
    }

    private static double[] shifted(double[] xy, double dx, double dy) {
        double[] out = xy.clone();
        for (int i = 0; i < out.length; i += 2) {
            out[i] += dx;
            out[i + 1] += dy;
        }
        return out;
    }

    private static double[][] concat(double[] first, double[][] rest) {
        double[][] all = new double[rest.length + 1][];
        all[0] = first;
        System.arraycopy(rest, 0, all, 1, rest.length);
        return all;
    }

    /** S = D_in − ½ inside the silhouette, −(D_out − ½) outside: continuous across its boundary, px. */
    private static float[] signedDistance(Mat m, int w, int h) {
        Mat inside = new Mat();
        Mat outside = new Mat();
        Mat inv = new Mat();
        opencv_imgproc.distanceTransform(m, inside, opencv_imgproc.DIST_L2, opencv_imgproc.DIST_MASK_PRECISE);
        opencv_core.bitwise_not(m, inv);
        opencv_imgproc.distanceTransform(inv, outside, opencv_imgproc.DIST_L2, opencv_imgproc.DIST_MASK_PRECISE);
        float[] s = new float[w * h];
        float[] a = new float[w];
        float[] b = new float[w];
        for (int y = 0; y < h; y++) {
            new FloatPointer(inside.ptr(y)).get(a, 0, w);
            new FloatPointer(outside.ptr(y)).get(b, 0, w);
            for (int x = 0; x < w; x++) {
                s[y * w + x] = a[x] > 0 ? a[x] - 0.5f : 0.5f - b[x];
            }
        }
        return s;
    }

    /** Worm pixels on every {@code step}-th row and column, in padded coordinates: {xs, ys}. */
    private static double[][] coverSamples(BinaryImage mask, int pad, int step) {
        int count = 0;
        for (int y = step / 2; y < mask.height(); y += step) {
            for (int x = step / 2; x < mask.width(); x += step) {
                count += mask.get(x, y) ? 1 : 0;
            }
        }
        double[] xs = new double[count];
        double[] ys = new double[count];
        int k = 0;
        for (int y = step / 2; y < mask.height(); y += step) {
            for (int x = step / 2; x < mask.width(); x += step) {
                if (mask.get(x, y)) {
                    xs[k] = x + pad;
                    ys[k++] = y + pad;
                }
            }
        }
        return new double[][] {xs, ys};
    }

    /** {@code v} resampled linearly onto {@code count} evenly spaced fractions. */
    static double[] resample(double[] v, int count) {
        double[] out = new double[count];
        for (int i = 0; i < count; i++) {
            double f = i * (v.length - 1) / (double) (count - 1);
            int j = Math.min(v.length - 2, (int) f);
            out[i] = v[j] + (f - j) * (v[j + 1] - v[j]);
        }
        return out;
    }
}
