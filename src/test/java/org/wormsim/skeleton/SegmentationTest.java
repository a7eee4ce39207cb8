package org.wormsim.skeleton;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.io.ModelConfigs;

class SegmentationTest {
    /** A digitised curve as a thinned skeleton has it: 8-connected pixel centres, no corner pixels. */
    private static Spine pixels(java.util.function.DoubleFunction<double[]> curve) {
        List<int[]> px = new ArrayList<>();
        for (int i = 0; i <= 100_000; i++) {
            double[] c = curve.apply(i / 100_000.0);
            int[] p = {(int) Math.round(c[0]), (int) Math.round(c[1])};
            int last = px.size() - 1;
            if (last >= 0 && px.get(last)[0] == p[0] && px.get(last)[1] == p[1]) {
                continue;
            }
            if (last >= 1 && Math.abs(px.get(last - 1)[0] - p[0]) <= 1 && Math.abs(px.get(last - 1)[1] - p[1]) <= 1) {
                px.remove(last);
            }
            px.add(p);
        }
        double[] xy = new double[2 * px.size()];
        for (int i = 0; i < px.size(); i++) {
            xy[2 * i] = px.get(i)[0];
            xy[2 * i + 1] = px.get(i)[1];
        }
        return Spine.of(xy);
    }

    /** Arc length along {@code path} of the point of the path nearest to (x, y); also its distance. */
    private static double[] arcPosition(Spine path, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        double at = 0;
        double s = 0;
        for (int k = 0; k + 1 < path.size(); k++) {
            double dx = path.x(k + 1) - path.x(k);
            double dy = path.y(k + 1) - path.y(k);
            double l2 = dx * dx + dy * dy;
            double u = Math.max(0, Math.min(1, ((x - path.x(k)) * dx + (y - path.y(k)) * dy) / l2));
            double d = Math.hypot(path.x(k) + u * dx - x, path.y(k) + u * dy - y);
            if (d < best) {
                best = d;
                at = s + u * Math.sqrt(l2);
            }
            s += Math.sqrt(l2);
        }
        return new double[] {at, best};
    }

    @Test
    void table1CutOfAPixelPathFollowsSegmentProportionsWithinOnePixelStep() {
        Segmentation seg = Segmentation.table1(ModelConfigs.defaults().body());
        Spine path = pixels(u -> new double[] {200 + 400 * Math.cos(u * Math.PI / 2), 100 + 400 * Math.sin(u * Math.PI / 2)});
        double len = path.length();

        Spine cut = seg.cut(path);

        assertEquals(26, cut.size());
        double[] f = seg.fractions();
        for (int i = 0; i < 26; i++) {
            double[] pos = arcPosition(path, cut.x(i), cut.y(i));
            assertTrue(pos[1] < 1e-9, "point " + i + " lies on the path");
            assertTrue(Math.abs(pos[0] - f[i] * len) <= Math.sqrt(2),
                    "point " + i + " at arc " + pos[0] + " px, Table 1 puts it at " + f[i] * len + " px");
        }
        assertEquals(path.x(0), cut.x(0), 1e-12);
        assertEquals(path.y(path.size() - 1), cut.y(25), 1e-12);
    }

    @Test
    void smoothedPixelPathsCutIntoTable1PiecesOfTheTrueLengthWithinOnePixel() {
        Segmentation seg = table1();
        double[] f = seg.fractions();
        for (double deg : new double[] {0, 10, 22.5, 30, 45, 60, 80}) {
            double a = Math.toRadians(deg);
            double trueLength = 800;
            Spine path = pixels(u -> new double[] {10 + u * trueLength * Math.cos(a), 20 + u * trueLength * Math.sin(a)});

            Spine cut = seg.cut(Segmentation.smooth(path, 3));

            for (int i = 0; i < 25; i++) {
                double piece = Math.hypot(cut.x(i + 1) - cut.x(i), cut.y(i + 1) - cut.y(i));
                assertEquals((f[i + 1] - f[i]) * trueLength, piece, 1.0, "piece " + (i + 1) + " at " + deg + "°");
            }
        }
    }

    @Test
    void rawStairStepsWouldOverstateLengthButSmoothingRemovesIt() {
        double a = Math.toRadians(22.5);
        Spine path = pixels(u -> new double[] {u * 800 * Math.cos(a), u * 800 * Math.sin(a)});

        double raw = path.length();
        double smooth = Segmentation.smooth(path, 3).length();

        assertTrue(raw > 1.05 * 800, "raw " + raw);
        assertEquals(800, smooth, 0.007 * 800);
    }

    private static Segmentation table1() {
        return Segmentation.table1(ModelConfigs.defaults().body());
    }

    @Test
    void table1FractionsAreTheSpecJointPositions() {
        double[] f = Segmentation.table1(ModelConfigs.defaults().body()).fractions();

        assertEquals(0.05, f[1], 1e-12);
        assertEquals(0.06, f[2], 1e-12);
        assertEquals(0.9, f[24], 1e-12);
    }

    @Test
    void uniformCutOfAStraightPathGivesEqualPieces() {
        Spine path = Spine.of(new double[] {0, 0, 3, 4, 6, 8, 10, 8});

        Spine cut = Segmentation.uniform(4).cut(path);

        assertEquals(5, cut.size());
        assertEquals(2.1, cut.x(1), 1e-12);
        assertEquals(2.8, cut.y(1), 1e-12);
        assertEquals(10, cut.x(4), 1e-12);
    }

    @Test
    void zeroLengthPathIsRefused() {
        Spine dot = Spine.of(new double[] {5, 5, 5, 5});

        assertThrows(IllegalArgumentException.class, () -> Segmentation.uniform(25).cut(dot));
    }
}
