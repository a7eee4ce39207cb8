package org.wormsim.analyzer;

import org.wormsim.base.ConfigException;
import org.wormsim.skeleton.Spine;

/**
 * Extends a pruned centre line along the body's axis to the tips (written here: OpenCV has no such
 * step). Thinning removes border pixels until one pixel is left, so it stops about one body
 * half-width short of a blunt end, and at a blunt end its last pixels often turn toward a corner
 * of the end (at a body 5 px wide, the last two or three pixels); a tip extended from those hooks
 * sideways. With h the body's half-width (the median of the distance transform along the path):
 * <ol>
 * <li><b>trim</b> both ends by {@value #TRIM_HALF_WIDTHS} × the smaller of h and the largest
 *     half-width along that end's last 2h (a narrow head is trimmed less), at least
 *     {@value #MIN_TRIM_PX} px, at most a quarter of the path: that is where thinning turns off
 *     the axis;</li>
 * <li><b>centre</b> what is left on the body's middle ({@link ChordCentring});</li>
 * <li>for each end, <b>direction</b>: the principal axis (least squares) of the centred path's
 *     last max({@value #MIN_FIT_PX} px, {@code fitHalfWidths} h), oriented outward;</li>
 * <li><b>walk</b> in steps of {@value #STEP} px from that end. For bodies wider than
 *     {@value #NARROW_PX} px each step is put on the midpoint of the chord across the body
 *     ({@link WormPatch#chord}), and the direction turns halfway toward the line through the last
 *     h of those midpoints (at most {@value #STEP} / h rad a step: a bend of radius h), so the
 *     walk follows a bending head; it goes straight once the chord is shorter than h (a tapering
 *     tip, where chords no longer tell the axis). Bodies {@value #NARROW_PX} px wide or narrower
 *     are walked straight: their last pixels cannot give a direction better than the fitted
 *     {@value #MIN_FIT_PX} px. The walk stops where it leaves the mask, or, capped,
 *     {@code maxHalfWidths} h beyond where the thinned path ended (the trimmed length plus
 *     that);</li>
 * <li><b>tip</b>: along the last direction, where the gray level first rises through halfway
 *     between the body's level (median of samples 2–4 px inside the mask's boundary) and the
 *     field's level 2 px outside it, sub-pixel by linear interpolation of bilinear samples 0.1 px
 *     apart, searched from 3 px inside to 3 px beyond the mask's boundary: the body's end on its
 *     boundary, which the mask overshoots by the 1–2 px that the 3×3 rule's edge term adds.
 *     Without such a crossing the tip is the mask's boundary (the smoothed mask's 0.5 level); a
 *     capped walk ends where it stopped.</li>
 * </ol>
 * The walks' points, about 1 px apart (sub-pixel coordinates), replace the trimmed ends.
 */
public final class EndExtension {
    /** Walking step, px. */
    static final double STEP = 0.5;
    static final double TRIM_HALF_WIDTHS = 1.5;
    static final double MIN_TRIM_PX = 2;
    static final double MIN_FIT_PX = 8;
    /** Bodies at most this wide (2h), px, are extended in a straight line. */
    static final double NARROW_PX = 6;
    private final Settings settings;
    private final ChordCentring centring = new ChordCentring();

    /**
     * @param enabled whether to extend at all
     * @param fitHalfWidths the end direction is fitted over this many half-widths of path (at least
     *     {@value #MIN_FIT_PX} px), &gt; 0
     * @param maxHalfWidths an end is extended by at most this many half-widths beyond the trimmed end, &gt; 0
     */
    public record Settings(boolean enabled, double fitHalfWidths, double maxHalfWidths) {
        public Settings {
            if (!(fitHalfWidths > 0 && fitHalfWidths <= 10)) {
                throw new ConfigException("fitHalfWidths", "must be in (0, 10], got " + fitHalfWidths);
            }
            if (!(maxHalfWidths > 0 && maxHalfWidths <= 10)) {
                throw new ConfigException("maxHalfWidths", "must be in (0, 10], got " + maxHalfWidths);
            }
        }
    }

    public EndExtension(Settings settings) {
        this.settings = settings;
    }

    /**
     * @param path the pruned centre line, pixel centres in {@code patch}'s coordinates
     * @param patch the worm's box
     * @return the path with both ends extended to the body's tips (the same path when disabled or
     *     when it has fewer than two points)
     */
    public Spine apply(Spine path, WormPatch patch) {
        if (!settings.enabled() || path.size() < 2 || !(path.length() > 0)) {
            return path;
        }
        double h = medianHalfWidth(path, patch);
        int[] kept = {0, path.size() - 1};
        double tailTrim = trim(path, patch, h, kept, 1);
        double headTrim = trim(path, patch, h, kept, 0);
        double[] all = path.toArray();
        Spine core = centring.apply(Spine.of(java.util.Arrays.copyOfRange(all, 2 * kept[0], 2 * kept[1] + 2)), patch);
        double[] tail = extended(core, patch, h, tailTrim);
        double[] head = extended(Spine.of(tail).reversed(), patch, h, headTrim);
        return Spine.of(head).reversed();
    }

    /** The median of the distance transform along the path, px (≥ 0.5). */
    static double medianHalfWidth(Spine path, WormPatch patch) {
        double[] d = new double[path.size()];
        for (int i = 0; i < d.length; i++) {
            d[i] = patch.halfWidth(path.x(i), path.y(i));
        }
        java.util.Arrays.sort(d);
        return Math.max(0.5, d[d.length / 2]);
    }

    /**
     * Moves {@code kept[end]} (0: the first point, 1: the last) inward past the end's trimmed
     * length: {@value #TRIM_HALF_WIDTHS} × the smaller of h and the largest half-width over the end's
     * last 2h, at least {@value #MIN_TRIM_PX} px, at most a quarter of the path. Returns the length trimmed.
     */
    private static double trim(Spine p, WormPatch patch, double h, int[] kept, int end) {
        int step = end == 1 ? -1 : 1;
        int i = kept[end];
        double hEnd = 0;
        double back = 0;
        for (int k = i; k != kept[1 - end] && back <= 2 * h; k += step) {
            hEnd = Math.max(hEnd, patch.halfWidth(p.x(k), p.y(k)));
            back += dist(p.x(k + step) - p.x(k), p.y(k + step) - p.y(k));
        }
        double want = Math.min(0.25 * p.length(), Math.max(MIN_TRIM_PX, TRIM_HALF_WIDTHS * Math.min(h, hEnd)));
        double s = 0;
        while (i + step != kept[1 - end]) {
            double d = dist(p.x(i + step) - p.x(i), p.y(i + step) - p.y(i));
            if (s + d > want) {
                break;
            }
            s += d;
            i += step;
        }
        kept[end] = i;
        return s;
    }

    /** {@code p}'s points with its last end walked out to the tip, interleaved x, y. */
    private double[] extended(Spine p, WormPatch patch, double h, double trimmed) {
        int keep = p.size() - 1;
        double fit = Math.max(MIN_FIT_PX, settings.fitHalfWidths() * h);
        int first = keep;
        double f = 0;
        while (first > 0 && f < fit) {
            f += seg(p, first);
            first--;
        }
        double[] d = axis(p, first, keep);
        double[] kept = p.toArray();
        if (d == null) {
            return kept;
        }
        double[] walk = walk(patch, p.x(keep), p.y(keep), d, h, trimmed + settings.maxHalfWidths() * h);
        double[] out = java.util.Arrays.copyOf(kept, kept.length + walk.length);
        System.arraycopy(walk, 0, out, kept.length, walk.length);
        return out;
    }

    /** √(dx² + dy²): path coordinates are pixels, far from where {@link Math#hypot}'s care for overflow matters. */
    static double dist(double dx, double dy) {
        return Math.sqrt(dx * dx + dy * dy);
    }

    static double seg(Spine p, int i) {
        return dist(p.x(i) - p.x(i - 1), p.y(i) - p.y(i - 1));
    }

    /** Points from (x, y) along the body to its tip, about 1 px apart, the tip last; interleaved. */
    private static double[] walk(WormPatch patch, double x, double y, double[] dir, double h, double max) {
        double dx = dir[0];
        double dy = dir[1];
        boolean narrow = 2 * h <= NARROW_PX;
        java.util.List<double[]> pts = new java.util.ArrayList<>();
        double px = x;
        double py = y;
        double walked = 0;
        double sincePoint = 0;
        boolean recentre = !narrow;
        boolean out = false;
        java.util.List<double[]> centres = new java.util.ArrayList<>();
        double turnPerStep = STEP / Math.max(2, h);
        while (walked < max) {
            double step = Math.min(STEP, max - walked);
            double qx = px + step * dx;
            double qy = py + step * dy;
            if (patch.coverage(qx, qy) < 0.5) {
                out = true;
                break;
            }
            if (recentre) {
                double[] c = patch.chord(qx, qy, -dy, dx, 2 * h + 2);
                if (c == null || c[2] < h) {
                    recentre = false;
                } else {
                    qx = c[0];
                    qy = c[1];
                    centres.add(new double[] {qx, qy});
                    double[] turned = turned(dx, dy, centres, h, turnPerStep);
                    dx = turned[0];
                    dy = turned[1];
                }
            }
            walked += step;
            sincePoint += step;
            px = qx;
            py = qy;
            if (sincePoint >= 1 - 1e-9) {
                pts.add(new double[] {px, py});
                sincePoint = 0;
            }
        }
        double t = out ? tip(patch, px, py, dx, dy) : 0;
        double tx = px + t * dx;
        double ty = py + t * dy;
        if (!pts.isEmpty()) {
            double[] last = pts.get(pts.size() - 1);
            if (dist(tx - last[0], ty - last[1]) < 0.5) {
                pts.remove(pts.size() - 1);
            }
        }
        if (dist(tx - x, ty - y) > 1e-6) {
            pts.add(new double[] {tx, ty});
        }
        double[] xy = new double[2 * pts.size()];
        for (int i = 0; i < pts.size(); i++) {
            xy[2 * i] = pts.get(i)[0];
            xy[2 * i + 1] = pts.get(i)[1];
        }
        return xy;
    }

    /**
     * The direction (dx, dy) turned halfway toward the line through the walk's centres over the
     * last h (at least 2 px), by at most {@code maxTurn} rad.
     */
    private static double[] turned(double dx, double dy, java.util.List<double[]> centres, double h, double maxTurn) {
        double[] now = centres.get(centres.size() - 1);
        double baseline = Math.max(2, h);
        for (int i = centres.size() - 2; i >= 0; i--) {
            double[] then = centres.get(i);
            double bx = now[0] - then[0];
            double by = now[1] - then[1];
            if (dist(bx, by) >= baseline) {
                double have = Math.atan2(dy, dx);
                double turn = Math.IEEEremainder(Math.atan2(by, bx) - have, 2 * Math.PI) / 2;
                turn = Math.max(-maxTurn, Math.min(maxTurn, turn));
                return new double[] {Math.cos(have + turn), Math.sin(have + turn)};
            }
        }
        return new double[] {dx, dy};
    }

    /** Distance from (x, y) along (ux, uy) to the body's end (see the class comment); may be negative. */
    private static double tip(WormPatch patch, double x, double y, double ux, double uy) {
        double edge = patch.boundary(x, y, ux, uy, 4);
        if (Double.isNaN(edge)) {
            edge = 0;
        }
        double[] inner = new double[9];
        for (int k = 0; k < inner.length; k++) {
            double t = edge - 4 + 0.25 * k;
            inner[k] = patch.gray(x + t * ux, y + t * uy);
        }
        java.util.Arrays.sort(inner);
        double body = inner[inner.length / 2];
        double field = patch.level(x + (edge + 2) * ux, y + (edge + 2) * uy);
        if (!(field - body > 0)) {
            return edge;
        }
        double half = (body + field) / 2;
        double prev = patch.gray(x + (edge - 3) * ux, y + (edge - 3) * uy);
        for (double t = edge - 2.9; t <= edge + 3 + 1e-9; t += 0.1) {
            double v = patch.gray(x + t * ux, y + t * uy);
            if (prev < half && v >= half) {
                return t - 0.1 + 0.1 * (half - prev) / (v - prev);
            }
            prev = v;
        }
        return edge;
    }

    /** Unit principal axis of points a … b of {@code p}, pointing from a toward b; null if degenerate. */
    static double[] axis(Spine p, int a, int b) {
        int m = b - a + 1;
        double mx = 0;
        double my = 0;
        for (int i = a; i <= b; i++) {
            mx += p.x(i) / m;
            my += p.y(i) / m;
        }
        double sxx = 0;
        double syy = 0;
        double sxy = 0;
        for (int i = a; i <= b; i++) {
            double dx = p.x(i) - mx;
            double dy = p.y(i) - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        return principal(sxx, syy, sxy, p.x(b) - p.x(a), p.y(b) - p.y(a));
    }

    /**
     * The unit eigenvector of the larger eigenvalue of the scatter matrix [[sxx, sxy], [sxy, syy]],
     * at angle θ = ½ atan2(2 sxy, sxx − syy), taken from cos 2θ and sin 2θ by the half-angle
     * formulas, and oriented along (ox, oy); null when (ox, oy) is zero.
     */
    static double[] principal(double sxx, double syy, double sxy, double ox, double oy) {
        if (ox == 0 && oy == 0) {
            return null;
        }
        double c2 = sxx - syy;
        double s2 = 2 * sxy;
        double r = Math.sqrt(c2 * c2 + s2 * s2);
        double ux;
        double uy;
        if (r == 0) {
            ux = 1;
            uy = 0;
        } else {
            ux = Math.sqrt(Math.max(0, (1 + c2 / r) / 2));
            uy = Math.copySign(Math.sqrt(Math.max(0, (1 - c2 / r) / 2)), s2);
        }
        return ux * ox + uy * oy < 0 ? new double[] {-ux, -uy} : new double[] {ux, uy};
    }
}
