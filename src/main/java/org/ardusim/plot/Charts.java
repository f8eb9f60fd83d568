package org.ardusim.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.util.List;
import java.util.Map;
import java.util.SortedMap;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.CategoryLabelPositions;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.Plot;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.category.BarRenderer;
import org.jfree.chart.renderer.category.StandardBarPainter;
import org.jfree.chart.renderer.xy.DeviationRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * The charts of the results, for the GUI's results dialog and the results folder's {@code plots/} alike, built
 * from neutral data (points by UAV id, counters by UAV id) in one style.
 *
 * <p>Many UAVs stay readable and cheap: up to {@value #MAX_LINES} UAVs get a line each (a legend up to
 * {@value #MAX_LEGEND}); more are drawn as one aggregate — the mean over all UAVs in each of {@value #BINS} x
 * intervals with the min–max range shaded — so a chart of 1000 UAVs costs about what a chart of one does.
 */
public final class Charts {
    /** Most UAVs drawn as a line each. */
    public static final int MAX_LINES = 40;
    /** Most lines given a legend entry. */
    public static final int MAX_LEGEND = 20;
    /** Most UAVs drawn as bar groups in a counters chart (beyond: a line per counter along the UAV ids). */
    public static final int MAX_BAR_UAVS = 40;
    /** x intervals of the aggregate of many UAVs. */
    public static final int BINS = 400;
    private static final Color PLOT_BACKGROUND = new Color(0xFAFBFC);
    private static final Color GRID = new Color(0xDDE1E6);
    private static final Color BAND = new Color(0x3574F0);
    private static final Color LABEL_BACKGROUND = new Color(255, 255, 255, 200);

    private Charts() {
    }

    /**
     * A line chart of a value per UAV: a line each in the UAV's map colour, or, beyond {@value #MAX_LINES} UAVs,
     * their aggregate (see the class comment).
     */
    public static ChartPicture perUav(String title, String xLabel, String yLabel, SortedMap<Integer, Points> byUav) {
        if (byUav.size() > MAX_LINES) {
            return aggregate(title, xLabel, yLabel, byUav);
        }
        List<Line> lines = new java.util.ArrayList<>(byUav.size());
        byUav.forEach((uav, p) -> lines.add(new Line("UAV " + uav, UavPalette.color(uav), p)));
        return lines(title, xLabel, yLabel, lines);
    }

    /** One named line of a chart, in a colour. */
    public record Line(String name, Color colour, Points points) {
    }

    /** A line chart of the given lines (a legend up to {@value #MAX_LEGEND} of them). */
    public static ChartPicture lines(String title, String xLabel, String yLabel, List<Line> lines) {
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, false);
        r.setDrawSeriesLineAsPath(true);
        int i = 0;
        for (Line line : lines) {
            XYSeries s = new XYSeries(line.name(), false, true);
            Points p = line.points();
            for (int k = 0; k < p.size(); k++) {
                s.add(p.x(k), p.y(k), false);
            }
            data.addSeries(s);
            r.setSeriesPaint(i, line.colour());
            r.setSeriesStroke(i, new BasicStroke(lines.size() > 10 ? 1.2f : 2f));
            i++;
        }
        JFreeChart chart = ChartFactory.createXYLineChart(title, xLabel, yLabel, data, PlotOrientation.VERTICAL,
                lines.size() <= MAX_LEGEND, true, false);
        chart.getXYPlot().setRenderer(r);
        style(chart);
        return new ChartPicture(chart);
    }

    private static ChartPicture aggregate(String title, String xLabel, String yLabel,
            SortedMap<Integer, Points> byUav) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (Points p : byUav.values()) {
            for (int k = 0; k < p.size(); k++) {
                lo = Math.min(lo, p.x(k));
                hi = Math.max(hi, p.x(k));
            }
        }
        int bins = hi > lo ? BINS : 1;
        double width = hi > lo ? (hi - lo) / bins : 1;
        long[] count = new long[bins];
        double[] sum = new double[bins];
        double[] min = new double[bins];
        double[] max = new double[bins];
        java.util.Arrays.fill(min, Double.POSITIVE_INFINITY);
        java.util.Arrays.fill(max, Double.NEGATIVE_INFINITY);
        for (Points p : byUav.values()) {
            for (int k = 0; k < p.size(); k++) {
                int b = Math.min(bins - 1, (int) ((p.x(k) - lo) / width));
                double y = p.y(k);
                count[b]++;
                sum[b] += y;
                min[b] = Math.min(min[b], y);
                max[b] = Math.max(max[b], y);
            }
        }
        YIntervalSeries s = new YIntervalSeries("mean of " + byUav.size() + " UAVs (shaded: min–max)", false, true);
        for (int b = 0; b < bins; b++) {
            if (count[b] > 0) {
                s.add(lo + (b + 0.5) * width, sum[b] / count[b], min[b], max[b]);
            }
        }
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        data.addSeries(s);
        JFreeChart chart = ChartFactory.createXYLineChart(title, xLabel, yLabel, data, PlotOrientation.VERTICAL,
                true, true, false);
        DeviationRenderer r = new DeviationRenderer(true, false);
        r.setSeriesPaint(0, BAND);
        r.setSeriesFillPaint(0, BAND);
        r.setSeriesStroke(0, new BasicStroke(1.8f));
        r.setAlpha(0.25f);
        chart.getXYPlot().setRenderer(r);
        style(chart);
        return new ChartPicture(chart);
    }

    /**
     * Named counters per UAV ({@code sent}, {@code delivered}, ...): up to {@value #MAX_BAR_UAVS} UAVs, a group of
     * bars per UAV, a bar per counter; more UAVs, a line per counter along the UAV ids.
     *
     * @param counters which counters, in this order (their labels in the legend)
     * @param labels   the legend label of each counter (same order)
     */
    public static ChartPicture countersPerUav(String title, String yLabel, List<String> counters, List<String> labels,
            SortedMap<Integer, Map<String, Long>> perUav) {
        if (perUav.size() > MAX_BAR_UAVS) {
            XYSeriesCollection data = new XYSeriesCollection();
            XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, false);
            r.setDrawSeriesLineAsPath(true);
            for (int c = 0; c < counters.size(); c++) {
                XYSeries s = new XYSeries(labels.get(c), false, true);
                for (var e : perUav.entrySet()) {
                    Long v = e.getValue().get(counters.get(c));
                    s.add((double) e.getKey(), v == null ? 0.0 : (double) v, false);
                }
                data.addSeries(s);
                r.setSeriesPaint(c, UavPalette.color(c));
                r.setSeriesStroke(c, new BasicStroke(1.2f));
            }
            JFreeChart chart = ChartFactory.createXYLineChart(title, "UAV", yLabel, data, PlotOrientation.VERTICAL,
                    true, true, false);
            chart.getXYPlot().setRenderer(r);
            style(chart);
            return new ChartPicture(chart);
        }
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (var e : perUav.entrySet()) {
            for (int c = 0; c < counters.size(); c++) {
                Long v = e.getValue().get(counters.get(c));
                data.addValue(v == null ? 0 : v, labels.get(c), "UAV " + e.getKey());
            }
        }
        JFreeChart chart = ChartFactory.createBarChart(title, null, yLabel, data, PlotOrientation.VERTICAL, true,
                true, false);
        CategoryPlot plot = chart.getCategoryPlot();
        BarRenderer r = (BarRenderer) plot.getRenderer();
        r.setBarPainter(new StandardBarPainter());
        r.setShadowVisible(false);
        r.setItemMargin(0.02);
        r.setMaximumBarWidth(0.06);
        for (int c = 0; c < counters.size(); c++) {
            r.setSeriesPaint(c, UavPalette.color(c));
        }
        if (perUav.size() > 12) {
            plot.getDomainAxis().setCategoryLabelPositions(CategoryLabelPositions.UP_90);
        }
        style(chart);
        return new ChartPicture(chart);
    }

    /**
     * A vertical line across an XY chart at {@code x}, labelled at its top (events such as state changes). The label
     * goes on the side of the line with more room: to its right in the left half of the axis, else to its left, so
     * a line near either edge keeps its label inside the plot.
     */
    public static void markX(ChartPicture chart, double x, String label, Color colour) {
        XYPlot plot = chart.chart().getXYPlot();
        boolean right = x < plot.getDomainAxis().getRange().getCentralValue();
        plot.addDomainMarker(marker(x, colour, new BasicStroke(1f, BasicStroke.CAP_BUTT,
                BasicStroke.JOIN_MITER, 10f, new float[] {4f, 3f}, 0f), label, 9,
                right ? RectangleAnchor.TOP_RIGHT : RectangleAnchor.TOP_LEFT,
                right ? TextAnchor.TOP_LEFT : TextAnchor.TOP_RIGHT));
    }

    /** A horizontal line across an XY chart at {@code y}, labelled (a threshold such as the collision distance). */
    public static void markY(ChartPicture chart, double y, String label, Color colour) {
        chart.chart().getXYPlot().addRangeMarker(marker(y, colour, new BasicStroke(1.5f), label, 10,
                RectangleAnchor.TOP_RIGHT, TextAnchor.BOTTOM_RIGHT));
    }

    private static ValueMarker marker(double value, Color colour, BasicStroke stroke, String label, int fontSize,
            RectangleAnchor anchor, TextAnchor textAnchor) {
        ValueMarker m = new ValueMarker(value, colour, stroke);
        if (label != null) {
            m.setLabel(label);
            m.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, fontSize));
            m.setLabelPaint(colour.darker());
            m.setLabelAnchor(anchor);
            m.setLabelTextAnchor(textAnchor);
            m.setLabelBackgroundColor(LABEL_BACKGROUND);
        }
        return m;
    }

    /** The look of every chart: white, a bold title, antialiased, a light plot area with light grid lines. */
    public static void style(JFreeChart chart) {
        chart.setBackgroundPaint(Color.WHITE);
        if (chart.getTitle() != null) {
            chart.getTitle().setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
        }
        chart.setAntiAlias(true);
        chart.setTextAntiAlias(true);
        Plot p = chart.getPlot();
        p.setBackgroundPaint(PLOT_BACKGROUND);
        p.setOutlineVisible(false);
        if (p instanceof XYPlot xy) {
            xy.setDomainGridlinePaint(GRID);
            xy.setRangeGridlinePaint(GRID);
        } else if (p instanceof CategoryPlot c) {
            c.setRangeGridlinePaint(GRID);
        }
    }
}
