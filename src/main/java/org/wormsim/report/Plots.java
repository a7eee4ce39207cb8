package org.wormsim.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.wormsim.base.AtomicFile;

/** Line plots of named series against a shared x axis, written as PNG with JFreeChart. */
public final class Plots {
    static final Color[] PALETTE = {new Color(0xd62728), new Color(0x1f77b4), new Color(0x2ca02c),
        new Color(0x9467bd), new Color(0xff7f0e), new Color(0x8c564b), new Color(0x7f7f7f), new Color(0x17becf)};

    /** One named series of (x, y) points; non-finite points are left out. */
    public record Series(String name, double[] x, double[] y) {
        public Series {
            if (x.length != y.length) {
                throw new IllegalArgumentException("x and y differ in length");
            }
            x = x.clone();
            y = y.clone();
        }
    }

    /**
     * One panel of a {@link #stacked} plot.
     *
     * @param yLabel the panel's y-axis label
     * @param lines series drawn as lines with markers
     * @param points series drawn as markers only (e.g. published values)
     */
    public record Panel(String yLabel, List<Series> lines, List<Series> points) {
        public Panel {
            lines = List.copyOf(lines);
            points = List.copyOf(points);
        }
    }

    private Plots() {
    }

    /**
     * Writes panels stacked over one shared x axis (logarithmic if {@code logX}); the i-th line
     * series has the same colour in every panel, and so has the i-th point series.
     */
    public static void stacked(String title, String xLabel, List<Panel> panels, boolean logX, Path png)
            throws IOException {
        ValueAxis x = logX ? new LogAxis(xLabel) : new NumberAxis(xLabel);
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(x);
        plot.setGap(8);
        for (Panel panel : panels) {
            List<Series> all = new ArrayList<>(panel.lines());
            all.addAll(panel.points());
            XYPlot p = linesChart("", xLabel, panel.yLabel(), all, logX).getXYPlot();
            XYLineAndShapeRenderer r = (XYLineAndShapeRenderer) p.getRenderer();
            for (int i = 0; i < all.size(); i++) {
                boolean line = i < panel.lines().size();
                int colour = line ? i : PALETTE.length - 1 - (i - panel.lines().size());
                r.setSeriesPaint(i, PALETTE[Math.floorMod(colour, PALETTE.length)]);
                r.setSeriesLinesVisible(i, line);
                r.setSeriesVisibleInLegend(i, panel == panels.get(0));
                r.setSeriesShape(i, line ? new Rectangle2D.Double(-3, -3, 6, 6) : new Ellipse2D.Double(-5, -5, 10, 10));
            }
            plot.add(p, 1);
        }
        JFreeChart chart = new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        AtomicFile.write(png, out -> ChartUtils.writeChartAsPNG(out, chart, Charts.WIDTH, 260 * panels.size() + 120));
    }

    /** Writes a line plot with markers; {@code logX} uses a logarithmic x axis. */
    public static void lines(String title, String xLabel, String yLabel, List<Series> series, boolean logX, Path png)
            throws IOException {
        Charts.write(png, linesChart(title, xLabel, yLabel, series, logX));
    }

    /** Writes the points of each series as markers only, unjoined (a scatter plot). */
    public static void points(String title, String xLabel, String yLabel, List<Series> series, Path png)
            throws IOException {
        JFreeChart chart = linesChart(title, xLabel, yLabel, series, false);
        XYLineAndShapeRenderer r = (XYLineAndShapeRenderer) chart.getXYPlot().getRenderer();
        for (int i = 0; i < series.size(); i++) {
            r.setSeriesLinesVisible(i, false);
        }
        ((NumberAxis) chart.getXYPlot().getDomainAxis()).setAutoRangeIncludesZero(false);
        Charts.write(png, chart);
    }

    static JFreeChart linesChart(String title, String xLabel, String yLabel, List<Series> series, boolean logX) {
        XYSeriesCollection data = new XYSeriesCollection();
        for (Series s : series) {
            XYSeries xy = new XYSeries(s.name(), false, true);
            for (int i = 0; i < s.x().length; i++) {
                if (Double.isFinite(s.x()[i]) && Double.isFinite(s.y()[i])) {
                    xy.add(s.x()[i], s.y()[i]);
                }
            }
            data.addSeries(xy);
        }
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, true);
        for (int i = 0; i < series.size(); i++) {
            r.setSeriesPaint(i, PALETTE[i % PALETTE.length]);
            r.setSeriesStroke(i, new BasicStroke(2f));
        }
        ValueAxis x = logX ? new LogAxis(xLabel) : new NumberAxis(xLabel);
        NumberAxis y = new NumberAxis(yLabel);
        y.setAutoRangeIncludesZero(false);
        XYPlot p = new XYPlot(data, x, y, r);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.LIGHT_GRAY);
        p.setDomainGridlinePaint(Color.LIGHT_GRAY);
        return new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, p, true);
    }
}
