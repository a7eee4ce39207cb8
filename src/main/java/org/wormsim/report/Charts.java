package org.wormsim.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Paint;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.CategoryAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.CombinedDomainCategoryPlot;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.LookupPaintScale;
import org.jfree.chart.renderer.category.StatisticalBarRenderer;
import org.jfree.chart.renderer.xy.DeviationRenderer;
import org.jfree.chart.renderer.xy.XYBlockRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.PaintScaleLegend;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.statistics.DefaultStatisticalCategoryDataset;
import org.jfree.data.xy.DefaultXYZDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;
import org.wormsim.base.AtomicFile;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FrameFeatures;
import org.wormsim.features.Stats;
import org.wormsim.io.FeatureTables.Named;

/**
 * The comparison's plots, drawn with JFreeChart and written as PNG: centroid velocity and
 * amplitude over time and as mean ± sd (after the original's Fig. 5), mean |bend| per joint ± sd
 * along the body (Fig. 6), and bend-angle kymograms. Simulation is drawn in blues, video in reds.
 */
final class Charts {
    static final int WIDTH = 900;
    static final int HEIGHT = 600;
    private static final Color[] SIM = {new Color(0x1f77b4), new Color(0x17becf), new Color(0x3949ab), new Color(0x6baed6)};
    private static final Color[] VIDEO = {new Color(0xd62728), new Color(0xff7f0e), new Color(0xad1457), new Color(0xfb6a4a)};

    private Charts() {
    }

    /** A clip's forward velocity per frame in the comparison's velocity unit. */
    private static double velocity(Comparison c, ClipFeatures f, FrameFeatures fr) {
        return c.allInMicrometres() ? fr.forwardVelocity() : fr.forwardVelocity() / f.meanLengthUm();
    }

    static String velocityLabel(Comparison c) {
        return c.allInMicrometres() ? "forward velocity (µm/s)" : "forward velocity (body lengths/s)";
    }

    private static List<Named> both(Comparison c) {
        List<Named> all = new ArrayList<>(c.simulation());
        all.addAll(c.video());
        return all;
    }

    private static Color colour(Comparison c, int i) {
        int ns = c.simulation().size();
        return i < ns ? SIM[i % SIM.length] : VIDEO[(i - ns) % VIDEO.length];
    }

    private static String label(Comparison c, int i) {
        int ns = c.simulation().size();
        return (i < ns ? "simulation: " : "video: ") + both(c).get(i).clip();
    }

    /** Velocity and amplitude against time, one line per clip, time from each clip's first frame. */
    static void timeSeries(Comparison c, Path png) throws IOException {
        write(png, timeSeriesChart(c));
    }

    static JFreeChart timeSeriesChart(Comparison c) {
        XYSeriesCollection vel = new XYSeriesCollection();
        XYSeriesCollection amp = new XYSeriesCollection();
        List<Named> all = both(c);
        for (int i = 0; i < all.size(); i++) {
            ClipFeatures f = all.get(i).features();
            XYSeries v = new XYSeries(label(c, i), false, true);
            XYSeries a = new XYSeries(label(c, i), false, true);
            double t0 = f.frames().isEmpty() ? 0 : f.frames().get(0).timeS();
            for (FrameFeatures fr : f.frames()) {
                double t = fr.timeS() - t0;
                v.add(t, finiteOrNull(velocity(c, f, fr)));
                a.add(t, finiteOrNull(fr.amplitudePercent()));
            }
            vel.addSeries(v);
            amp.addSeries(a);
        }
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(new NumberAxis("time (s)"));
        XYPlot top = linePlot(c, vel, velocityLabel(c));
        plot.add(top, 1);
        plot.add(linePlot(c, amp, "amplitude (% of length)"), 1);
        plot.setFixedLegendItems(top.getLegendItems());
        return new JFreeChart("Centroid velocity and amplitude", JFreeChart.DEFAULT_TITLE_FONT, plot, true);
    }

    private static XYPlot linePlot(Comparison c, XYSeriesCollection data, String yLabel) {
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, false);
        for (int i = 0; i < data.getSeriesCount(); i++) {
            r.setSeriesPaint(i, colour(c, i));
            r.setSeriesStroke(i, new BasicStroke(1.5f));
        }
        NumberAxis y = new NumberAxis(yLabel);
        y.setAutoRangeIncludesZero(true);
        XYPlot p = new XYPlot(data, null, y, r);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return p;
    }

    /** Mean ± sd over all frames of each side: velocity and amplitude bars. */
    static void summaryBars(Comparison c, Path png) throws IOException {
        write(png, summaryBarsChart(c));
    }

    static JFreeChart summaryBarsChart(Comparison c) {
        DefaultStatisticalCategoryDataset vel = new DefaultStatisticalCategoryDataset();
        DefaultStatisticalCategoryDataset amp = new DefaultStatisticalCategoryDataset();
        for (int side = 0; side < 2; side++) {
            List<Named> clips = side == 0 ? c.simulation() : c.video();
            String key = side == 0 ? "simulation" : "video";
            List<Double> v = new ArrayList<>();
            List<Double> a = new ArrayList<>();
            for (Named n : clips) {
                for (FrameFeatures fr : n.features().frames()) {
                    v.add(velocity(c, n.features(), fr));
                    a.add(fr.amplitudePercent());
                }
            }
            Stats sv = Stats.of(v.stream().mapToDouble(Double::doubleValue).toArray());
            Stats sa = Stats.of(a.stream().mapToDouble(Double::doubleValue).toArray());
            vel.add(sv.mean(), sv.sd(), key, "forward velocity");
            amp.add(sa.mean(), sa.sd(), key, "amplitude");
        }
        CombinedDomainCategoryPlot plot = new CombinedDomainCategoryPlot(new CategoryAxis());
        CategoryPlot top = barPlot(vel, velocityLabel(c));
        plot.add(top, 1);
        plot.add(barPlot(amp, "amplitude (% of length)"), 1);
        plot.setFixedLegendItems(top.getLegendItems());
        return new JFreeChart("Simulation vs video: mean ± sd over frames", JFreeChart.DEFAULT_TITLE_FONT, plot, true);
    }

    private static CategoryPlot barPlot(DefaultStatisticalCategoryDataset d, String yLabel) {
        StatisticalBarRenderer r = new StatisticalBarRenderer();
        r.setSeriesPaint(0, SIM[0]);
        r.setSeriesPaint(1, VIDEO[0]);
        r.setErrorIndicatorPaint(Color.BLACK);
        CategoryPlot p = new CategoryPlot(d, null, new NumberAxis(yLabel), r);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return p;
    }

    /** Mean |bend| ± sd of |bend| per joint, against the joint's position along the body. */
    static void bendPerJoint(Comparison c, Path png) throws IOException {
        write(png, bendPerJointChart(c));
    }

    static JFreeChart bendPerJointChart(Comparison c) {
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        List<Named> all = both(c);
        for (int i = 0; i < all.size(); i++) {
            ClipFeatures f = all.get(i).features();
            double[] pos = f.jointPositions();
            YIntervalSeries s = new YIntervalSeries(label(c, i));
            for (int j = 1; j <= f.jointCount(); j++) {
                double[] abs = new double[f.frames().size()];
                for (int k = 0; k < abs.length; k++) {
                    abs[k] = Math.abs(f.frames().get(k).bend(j));
                }
                Stats st = Stats.of(abs);
                if (st.n() > 0) {
                    double sd = Double.isFinite(st.sd()) ? st.sd() : 0;
                    s.add(pos[j - 1], st.mean(), st.mean() - sd, st.mean() + sd);
                }
            }
            data.addSeries(s);
        }
        DeviationRenderer r = new DeviationRenderer(true, true);
        for (int i = 0; i < all.size(); i++) {
            Color col = colour(c, i);
            r.setSeriesPaint(i, col);
            r.setSeriesFillPaint(i, new Color(col.getRed(), col.getGreen(), col.getBlue(), 60));
            r.setSeriesStroke(i, new BasicStroke(2f));
        }
        r.setAlpha(0.25f);
        NumberAxis x = new NumberAxis("position of joint along the body (head 0 → tail 1)");
        x.setRange(0, 1);
        XYPlot p = new XYPlot(data, x, new NumberAxis("mean |bend angle| (rad), band ± sd"), r);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.LIGHT_GRAY);
        return new JFreeChart("Bend per joint", JFreeChart.DEFAULT_TITLE_FONT, p, true);
    }

    /** The bend at every joint (rows, head at top) over time (columns), colour-coded in ±zMax rad. */
    static void kymogram(String title, ClipFeatures f, double zMax, Path png) throws IOException {
        write(png, kymogramChart(title, f, zMax));
    }

    static JFreeChart kymogramChart(String title, ClipFeatures f, double zMax) {
        int n = f.frames().size();
        int joints = f.jointCount();
        double t0 = n == 0 ? 0 : f.frames().get(0).timeS();
        List<double[]> cells = new ArrayList<>();
        for (FrameFeatures fr : f.frames()) {
            for (int j = 1; j <= joints; j++) {
                double b = fr.bend(j);
                if (Double.isFinite(b)) {
                    cells.add(new double[] {fr.timeS() - t0, j, Math.max(-zMax, Math.min(zMax, b))});
                }
            }
        }
        double[][] xyz = new double[3][cells.size()];
        for (int k = 0; k < cells.size(); k++) {
            for (int q = 0; q < 3; q++) {
                xyz[q][k] = cells.get(k)[q];
            }
        }
        DefaultXYZDataset d = new DefaultXYZDataset();
        d.addSeries("bend", xyz);
        XYBlockRenderer r = new XYBlockRenderer();
        r.setBlockWidth(n > 1 ? (f.frames().get(n - 1).timeS() - t0) / (n - 1) : 1);
        r.setBlockHeight(1);
        LookupPaintScale scale = divergingScale(zMax);
        r.setPaintScale(scale);
        NumberAxis x = new NumberAxis("time (s)");
        NumberAxis y = new NumberAxis("joint (head → tail)");
        y.setInverted(true);
        y.setRange(0.5, joints + 0.5);
        XYPlot p = new XYPlot(d, x, y, r);
        p.setBackgroundPaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, p, false);
        PaintScaleLegend legend = new PaintScaleLegend(scale, new NumberAxis("bend (rad)"));
        legend.setPosition(RectangleEdge.RIGHT);
        legend.setMargin(4, 4, 40, 4);
        chart.addSubtitle(legend);
        return chart;
    }

    /** Blue (−zMax) through white (0) to red (+zMax); frames without a skeleton stay grey. */
    static LookupPaintScale divergingScale(double zMax) {
        LookupPaintScale s = new LookupPaintScale(-zMax, zMax, new Color(0, 0, 0, 0));
        int steps = 20;
        for (int i = 0; i < steps; i++) {
            double u = (double) i / (steps - 1);
            double z = -zMax + 2 * zMax * i / steps;
            s.add(z, blend(u));
        }
        return s;
    }

    private static Paint blend(double u) {
        Color lo = new Color(0x2166ac);
        Color hi = new Color(0xb2182b);
        Color mid = Color.WHITE;
        Color a = u < 0.5 ? lo : mid;
        Color b = u < 0.5 ? mid : hi;
        double w = u < 0.5 ? u * 2 : (u - 0.5) * 2;
        return new Color((int) (a.getRed() + w * (b.getRed() - a.getRed())),
                (int) (a.getGreen() + w * (b.getGreen() - a.getGreen())),
                (int) (a.getBlue() + w * (b.getBlue() - a.getBlue())));
    }

    private static Double finiteOrNull(double v) {
        return Double.isFinite(v) ? v : null;
    }

    static void write(Path png, JFreeChart chart) throws IOException {
        chart.setBackgroundPaint(Color.WHITE);
        AtomicFile.write(png, out -> ChartUtils.writeChartAsPNG(out, chart, WIDTH, HEIGHT));
    }
}
