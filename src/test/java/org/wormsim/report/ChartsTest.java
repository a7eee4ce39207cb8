package org.wormsim.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.List;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.xy.XYDataset;
import org.jfree.data.xy.XYZDataset;
import org.junit.jupiter.api.Test;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.FrameFeatures;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.io.FeatureTables.Named;

/**
 * The plots show the data they are named for: each chart's series are read back and compared with
 * the clips' frames, computed here independently of the chart code, and a line plot's marker is
 * found at the pixel its value maps to.
 */
class ChartsTest {
    private static ClipFeatures clip(double amplitude, double frequency) {
        return FeatureExtractor.extract(new SyntheticWorm(1000, amplitude, 0.6, frequency)
                .series(25, 200, SyntheticWorm.table1()));
    }

    private static final Comparison C = new Comparison(List.of(new Named("sim", clip(12, 0.3))),
            List.of(new Named("video", clip(18, 0.45))));

    @Test
    void bendPerJointPlotsEachClipsMeanAbsoluteBendAtItsJointPositions() {
        XYDataset d = ((XYPlot) Charts.bendPerJointChart(C).getPlot()).getDataset();
        assertEquals(2, d.getSeriesCount());
        for (int s = 0; s < 2; s++) {
            ClipFeatures f = s == 0 ? C.simulation().get(0).features() : C.video().get(0).features();
            assertEquals(f.jointCount(), d.getItemCount(s));
            for (int j = 1; j <= f.jointCount(); j++) {
                double sum = 0;
                for (FrameFeatures fr : f.frames()) {
                    sum += Math.abs(fr.bend(j));
                }
                assertEquals(f.jointPositions()[j - 1], d.getXValue(s, j - 1), 1e-12);
                assertEquals(sum / f.frames().size(), d.getYValue(s, j - 1), 1e-12, "series " + s + " joint " + j);
            }
        }
    }

    @Test
    void timeSeriesPlotsEveryFramesVelocityAndAmplitude() {
        CombinedDomainXYPlot plot = (CombinedDomainXYPlot) Charts.timeSeriesChart(C).getPlot();
        XYDataset vel = plot.getSubplots().get(0).getDataset();
        XYDataset amp = plot.getSubplots().get(1).getDataset();
        ClipFeatures f = C.video().get(0).features();
        FrameFeatures fr = f.frames().get(17);
        assertEquals(fr.timeS() - f.frames().get(0).timeS(), vel.getXValue(1, 17), 1e-12);
        assertTrue(C.allInMicrometres());
        assertEquals(fr.forwardVelocity(), vel.getYValue(1, 17), 1e-9, "µm/s when every clip is in µm");
        assertEquals(fr.amplitudePercent(), amp.getYValue(1, 17), 1e-12);
    }

    @Test
    void kymogramCellsAreTheBendOfEachJointAndFrame() {
        ClipFeatures f = C.simulation().get(0).features();
        XYZDataset d = (XYZDataset) ((XYPlot) Charts.kymogramChart("k", f, 10).getPlot()).getDataset();
        int k = 5 * f.jointCount() + 7;
        assertEquals(f.frames().get(5).timeS() - f.frames().get(0).timeS(), d.getXValue(0, k), 1e-12);
        assertEquals(8, d.getYValue(0, k), 0);
        assertEquals(f.frames().get(5).bend(8), d.getZValue(0, k), 1e-12);
    }

    /** A known point of a line plot is drawn at the pixel its value maps to, in its series' colour. */
    @Test
    void aLinePlotDrawsItsPointsWhereTheirValuesMap() {
        Plots.Series s = new Plots.Series("a", new double[] {1, 2, 3}, new double[] {10, 30, 20});
        JFreeChart chart = Plots.linesChart("t", "x", "y", List.of(s), false);
        BufferedImage img = new BufferedImage(900, 600, BufferedImage.TYPE_INT_RGB);
        ChartRenderingInfo info = new ChartRenderingInfo();
        chart.draw(img.createGraphics(), new Rectangle2D.Double(0, 0, 900, 600), info);
        Rectangle2D area = info.getPlotInfo().getDataArea();
        XYPlot p = (XYPlot) chart.getPlot();
        int px = (int) Math.round(p.getDomainAxis().valueToJava2D(2, area, RectangleEdge.BOTTOM));
        int py = (int) Math.round(p.getRangeAxis().valueToJava2D(30, area, RectangleEdge.LEFT));
        assertTrue(near(img, px, py, Plots.PALETTE[0].getRGB()), "marker of (2, 30) at pixel " + px + "," + py);
        int qy = (int) Math.round(p.getRangeAxis().valueToJava2D(12, area, RectangleEdge.LEFT));
        assertTrue(!near(img, px, qy, Plots.PALETTE[0].getRGB()), "nothing drawn at (2, 12)");
    }

    private static boolean near(BufferedImage img, int x, int y, int rgb) {
        for (int dy = -2; dy <= 2; dy++) {
            for (int dx = -2; dx <= 2; dx++) {
                int p = img.getRGB(x + dx, y + dy);
                int d = Math.abs(((p >> 16) & 255) - ((rgb >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((rgb >> 8) & 255))
                        + Math.abs((p & 255) - (rgb & 255));
                if (d < 40) {
                    return true;
                }
            }
        }
        return false;
    }
}
