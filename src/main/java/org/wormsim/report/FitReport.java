package org.wormsim.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.Version;

/**
 * The fit's report page ({@code index.html}): what was fitted to what, the parameters (bounds,
 * start, fitted), every objective feature for target vs paper defaults vs fitted with its z-score,
 * the convergence plot (objective of every evaluation and the best so far) and per-joint profile
 * plots, with links to the full compare reports of paper and fitted against the clip targets.
 */
public final class FitReport {
    /** A free parameter: bounds, paper value, fitted value. */
    public record Parameter(String key, String bounds, double paper, double fitted) {
    }

    /** A scalar feature of a target: its value ± scale, and the paper's and fitted model's values. */
    public record Feature(String target, String feature, double value, double scale, double paper, double fitted) {
        double z(double v) {
            return (v - value) / scale;
        }
    }

    /** A per-joint profile of a target, the paper model and the fitted model. */
    public record Profile(String target, String feature, String unit, double[] position, double[] value, double[] paper,
            double[] fitted) {
    }

    /**
     * Everything on the page.
     *
     * @param targets one line per target: name, description, features used and not used
     * @param objectivePaper the paper defaults' objective
     * @param objectiveFitted the fitted model's objective
     * @param history objective of every evaluation, in order
     * @param compareReports links (relative) to compare reports, with a label each
     */
    public record Content(List<String> targets, List<Parameter> parameters, List<Feature> features,
            List<Profile> profiles, double objectivePaper, double objectiveFitted, List<Double> history,
            List<String[]> compareReports, String settings) {
    }

    private FitReport() {
    }

    /** Writes {@code index.html} and its figures into {@code dir}; returns the files written. */
    public static List<String> write(Content c, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<String> files = new ArrayList<>();
        convergence(c.history(), dir.resolve("convergence.png"));
        files.add("convergence.png");
        List<String> figures = new ArrayList<>();
        for (int i = 0; i < c.profiles().size(); i++) {
            String name = "profile_" + i + ".png";
            profile(c.profiles().get(i), dir.resolve(name));
            figures.add(name);
            files.add(name);
        }
        AtomicFile.writeString(dir.resolve("index.html"), html(c, figures));
        files.add("index.html");
        return files;
    }

    static void convergence(List<Double> history, Path png) throws IOException {
        XYSeries each = new XYSeries("each evaluation");
        XYSeries best = new XYSeries("best so far");
        double b = Double.POSITIVE_INFINITY;
        for (int i = 0; i < history.size(); i++) {
            double v = Math.max(history.get(i), 1e-6);
            each.add(i + 1, v);
            b = Math.min(b, v);
            best.add(i + 1, b);
        }
        XYSeriesCollection data = new XYSeriesCollection();
        data.addSeries(each);
        data.addSeries(best);
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer();
        r.setSeriesLinesVisible(0, false);
        r.setSeriesShapesVisible(0, true);
        r.setSeriesPaint(0, new Color(0x9e9e9e));
        r.setSeriesShape(0, new java.awt.geom.Ellipse2D.Double(-1.5, -1.5, 3, 3));
        r.setSeriesShapesVisible(1, false);
        r.setSeriesPaint(1, new Color(0xd62728));
        r.setSeriesStroke(1, new BasicStroke(2.5f));
        LogAxis y = new LogAxis("objective J (log scale; failed runs " + String.format(Locale.ROOT, "%.0e", 1e6) + ")");
        y.setSmallestValue(1e-6);
        XYPlot p = new XYPlot(data, new NumberAxis("evaluation"), y, r);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(Color.LIGHT_GRAY);
        Charts.write(png, new JFreeChart("Convergence", JFreeChart.DEFAULT_TITLE_FONT, p, true));
    }

    static void profile(Profile pr, Path png) throws IOException {
        Plots.lines(pr.feature() + " per joint", "position of joint along the body (head 0 → tail 1)",
                pr.feature() + " (" + pr.unit() + ")", List.of(
                        new Plots.Series("target " + pr.target(), pr.position(), pr.value()),
                        new Plots.Series("paper defaults", pr.position(), pad(pr.paper(), pr.position().length)),
                        new Plots.Series("fitted", pr.position(), pad(pr.fitted(), pr.position().length))), false, png);
    }

    private static double[] pad(double[] v, int n) {
        double[] out = new double[n];
        java.util.Arrays.fill(out, Double.NaN);
        System.arraycopy(v, 0, out, 0, Math.min(n, v.length));
        return out;
    }

    private static String html(Content c, List<String> figures) {
        StringBuilder b = new StringBuilder();
        b.append("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>wormsim fit</title>\n")
                .append("<style>body{font-family:sans-serif;margin:2em;max-width:1900px}table{border-collapse:collapse}")
                .append("td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}td:first-child,td:nth-child(2){text-align:left}")
                .append(".row img{width:49%}img{max-width:100%}</style></head><body>\n")
                .append("<h1>Fit</h1>\n<p>wormsim ").append(esc(Version.get())).append(". ").append(esc(c.settings()))
                .append(" Objective and scales: docs/FIT.md.</p>\n")
                .append(String.format(Locale.ROOT, "<p>Objective J: paper defaults <b>%.4g</b>, fitted <b>%.4g</b> "
                        + "(0 = perfect; 1 = every feature one scale off).</p>\n", c.objectivePaper(), c.objectiveFitted()))
                .append("<h2>Targets</h2>\n<ul>\n");
        for (String t : c.targets()) {
            b.append("<li>").append(esc(t)).append("</li>\n");
        }
        b.append("</ul>\n<h2>Parameters</h2>\n<table><tr><th>key</th><th>bounds</th><th>paper</th><th>fitted</th></tr>\n");
        for (Parameter p : c.parameters()) {
            b.append("<tr><td>").append(esc(p.key())).append("</td><td>").append(esc(p.bounds())).append("</td><td>")
                    .append(num(p.paper())).append("</td><td>").append(num(p.fitted())).append("</td></tr>\n");
        }
        b.append("</table>\n<h2>Features</h2>\n<p>z = (model − target) / scale.</p>\n<table><tr><th>target</th>"
                + "<th>feature</th><th>target</th><th>scale</th><th>paper</th><th>z</th><th>fitted</th><th>z</th></tr>\n");
        for (Feature f : c.features()) {
            b.append("<tr><td>").append(esc(f.target())).append("</td><td>").append(esc(f.feature())).append("</td><td>")
                    .append(num(f.value())).append("</td><td>").append(num(f.scale())).append("</td><td>")
                    .append(num(f.paper())).append("</td><td>").append(num(f.z(f.paper()))).append("</td><td>")
                    .append(num(f.fitted())).append("</td><td>").append(num(f.z(f.fitted()))).append("</td></tr>\n");
        }
        b.append("</table>\n<h2>Convergence</h2>\n<img src=\"convergence.png\" alt=\"objective of each evaluation\">\n");
        if (!figures.isEmpty()) {
            b.append("<h2>Profiles along the body</h2>\n<div class=\"row\">");
            for (String f : figures) {
                b.append("<img src=\"").append(f).append("\" alt=\"profile\">");
            }
            b.append("</div>\n");
        }
        if (!c.compareReports().isEmpty()) {
            b.append("<h2>Full comparisons</h2>\n<ul>\n");
            for (String[] r : c.compareReports()) {
                b.append("<li><a href=\"").append(esc(r[0])).append("\">").append(esc(r[1])).append("</a></li>\n");
            }
            b.append("</ul>\n");
        }
        return b.append("</body></html>\n").toString();
    }

    private static String num(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.4g", v) : "—";
    }

    private static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
