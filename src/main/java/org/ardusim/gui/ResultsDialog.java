package org.ardusim.gui;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.stream.Stream;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.JTextArea;
import javax.swing.SwingWorker;
import javax.swing.WindowConstants;
import org.ardusim.experiment.RunResult;
import org.ardusim.experiment.output.PathCsv;
import org.ardusim.experiment.output.PathSample;
import org.ardusim.experiment.output.ReportText;
import org.ardusim.experiment.output.RunSummary;
import org.ardusim.experiment.output.UavResult;
import org.ardusim.plot.UavPalette;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.category.BarRenderer;
import org.jfree.chart.renderer.category.StandardBarPainter;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * What a run produced, at its end: the outcome, the report (as {@code report.txt} says it), plots (altitude over time per
 * UAV from the path samples, the radio's counters) and two choices for the results folder the runner has
 * already written under {@code output.folder}: <b>Save…</b> copies it into a folder you choose, <b>Discard</b>
 * deletes it. Files are read, copied and deleted off the event thread.
 */
public final class ResultsDialog extends JDialog {
    private static final Color PLOT_BACKGROUND = new Color(0xFAFBFC);
    private static final Color GRID = new Color(0xDDE1E6);
    private final Path folder;
    private final JTextArea report = new JTextArea();
    private final JPanel altitude = new JPanel(new BorderLayout());
    private final JPanel radio = new JPanel(new BorderLayout());
    private final JButton save = new JButton("Save…");
    private final JButton discard = new JButton("Discard");
    private final JButton close = new JButton("Close");
    private volatile boolean plotsReady;
    private volatile boolean discarded;
    private Path savedTo;

    public ResultsDialog(Window owner, RunResult result) {
        super(owner, "Results — " + result.outcome(), ModalityType.MODELESS);
        this.folder = result.folder().orElseThrow(() -> new IllegalArgumentException("no results folder"));
        setName("results");
        RunSummary summary = result.summary().orElse(null);

        JLabel head = new JLabel("<html><b>" + result.outcome() + "</b> — " + escape(result.reason())
                + "<br><span style='color:#6a737d'>Written to " + escape(folder.toAbsolutePath().toString())
                + "</span></html>");
        head.setName("results.head");
        head.setBorder(BorderFactory.createEmptyBorder(10, 12, 8, 12));

        report.setName("results.report");
        report.setEditable(false);
        report.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        report.setText(summary == null ? "" : ReportText.format(summary));
        report.setCaretPosition(0);

        altitude.setName("results.altitude");
        altitude.add(new JLabel("Reading the flown paths…", JLabel.CENTER));
        radio.setName("results.radio");
        if (summary != null) {
            radio.add(radioChart(summary.radio().total()));
        }

        JTabbedPane tabs = new JTabbedPane();
        tabs.setName("results.tabs");
        tabs.addTab("Report", new JScrollPane(report));
        tabs.addTab("Altitude", altitude);
        tabs.addTab("Radio", radio);
        for (ProtocolPlot spec : PROTOCOL_PLOTS) {
            Path csv = folder.resolve(spec.file());
            if (Files.isRegularFile(csv)) {
                JPanel panel = new JPanel(new BorderLayout());
                panel.setName("results.plot." + spec.file());
                panel.add(new JLabel("Reading " + spec.file() + "…", JLabel.CENTER));
                tabs.addTab(spec.tab(), panel);
                loadProtocolPlot(spec, csv, panel);
            }
        }

        save.setName("results.save");
        discard.setName("results.discard");
        close.setName("results.close");
        save.setToolTipText("Copy the results folder into a folder you choose");
        discard.setToolTipText("Delete the results folder " + folder.getFileName());
        save.addActionListener(e -> chooseAndSave());
        discard.addActionListener(e -> confirmAndDiscard());
        close.addActionListener(e -> dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 8, 8));
        buttons.add(save);
        buttons.add(discard);
        buttons.add(close);

        getContentPane().add(head, BorderLayout.NORTH);
        getContentPane().add(tabs, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        setSize(900, 640);
        setLocationRelativeTo(owner);
        loadAltitudes(summary == null ? List.of() : summary.uavs());
    }

    /** The results folder this dialog is about. */
    public Path folder() {
        return folder;
    }

    /** Whether both plots are built. Any thread. */
    public boolean plotsReady() {
        return plotsReady;
    }

    /** Whether Discard deleted the folder. Any thread. */
    public boolean discarded() {
        return discarded;
    }

    /** The report text shown. Event thread. */
    public String reportText() {
        return report.getText();
    }

    /** Where the last Save copied the folder, else null. Event thread. */
    public Path savedTo() {
        return savedTo;
    }

    // ---- plots -----------------------------------------------------------------------------------------------

    private void loadAltitudes(List<UavResult> uavs) {
        new SwingWorker<XYSeriesCollection, Void>() {
            @Override
            protected XYSeriesCollection doInBackground() throws IOException {
                XYSeriesCollection data = new XYSeriesCollection();
                for (UavResult u : uavs) {
                    Path csv = folder.resolve(PathCsv.fileName(u.uav()));
                    if (!Files.isRegularFile(csv)) {
                        continue;
                    }
                    XYSeries s = new XYSeries("UAV " + u.uav(), false, true);
                    List<PathSample> path = PathCsv.read(csv);
                    int step = Math.max(1, path.size() / 2000);   // enough points for a plot a screen wide
                    for (int i = 0; i < path.size(); i += step) {
                        s.add(path.get(i).timeS(), path.get(i).zM(), false);
                    }
                    data.addSeries(s);
                }
                return data;
            }

            @Override
            protected void done() {
                altitude.removeAll();
                try {
                    altitude.add(altitudeChart(get(), uavs));
                } catch (ExecutionException e) {
                    altitude.add(new JLabel("Cannot read the paths: " + e.getCause().getMessage(), JLabel.CENTER));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                altitude.revalidate();
                altitude.repaint();
                plotsReady = true;
            }
        }.execute();
    }

    /**
     * A protocol result file plotted per UAV: {@code x} and {@code y} name columns of a CSV with a {@code uav}
     * column (the built-in protocols' files; docs/gui.md lists them).
     */
    record ProtocolPlot(String file, String tab, String title, String x, String xLabel, String y, String yLabel) {
    }

    static final List<ProtocolPlot> PROTOCOL_PLOTS = List.of(
            new ProtocolPlot("lag.csv", "Lag", "Time lag against the reference flight (loadtest)", "mark_m",
                    "distance along the path (m)", "lag_s", "lag (s)"),
            new ProtocolPlot("formation.csv", "Formation error", "Distance to the formation slot (followme)",
                    "time_s", "time (s)", "error_m", "error (m)"));

    /** At most this many UAVs get a line of their own in a protocol plot (a legend of 1000 helps nobody). */
    private static final int MAX_PLOT_SERIES = 40;

    private void loadProtocolPlot(ProtocolPlot spec, Path csv, JPanel panel) {
        new SwingWorker<XYSeriesCollection, Void>() {
            @Override
            protected XYSeriesCollection doInBackground() throws IOException {
                List<String> lines = Files.readAllLines(csv);
                if (lines.isEmpty()) {
                    return new XYSeriesCollection();
                }
                List<String> header = List.of(lines.get(0).split(","));
                int ui = header.indexOf("uav");
                int xi = header.indexOf(spec.x());
                int yi = header.indexOf(spec.y());
                if (ui < 0 || xi < 0 || yi < 0) {
                    throw new IOException(spec.file() + " lacks the columns uav, " + spec.x() + ", " + spec.y());
                }
                Map<Integer, XYSeries> byUav = new java.util.TreeMap<>();
                for (String line : lines.subList(1, lines.size())) {
                    String[] f = line.split(",");
                    if (f.length <= Math.max(ui, Math.max(xi, yi))) {
                        continue;
                    }
                    int uav = Integer.parseInt(f[ui].trim());
                    XYSeries series = byUav.get(uav);
                    if (series == null) {
                        if (byUav.size() >= MAX_PLOT_SERIES) {
                            continue;
                        }
                        series = new XYSeries("UAV " + uav, false, true);
                        byUav.put(uav, series);
                    }
                    series.add(Double.parseDouble(f[xi]), Double.parseDouble(f[yi]), false);
                }
                XYSeriesCollection data = new XYSeriesCollection();
                byUav.values().forEach(data::addSeries);
                return data;
            }

            @Override
            protected void done() {
                panel.removeAll();
                try {
                    XYSeriesCollection data = get();
                    JFreeChart chart = ChartFactory.createXYLineChart(spec.title(), spec.xLabel(), spec.yLabel(),
                            data, PlotOrientation.VERTICAL, data.getSeriesCount() <= 20, true, false);
                    style(chart);
                    XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, false);
                    for (int i = 0; i < data.getSeriesCount(); i++) {
                        String key = String.valueOf(data.getSeriesKey(i));
                        r.setSeriesPaint(i, UavPalette.color(Integer.parseInt(key.substring(4))));
                        r.setSeriesStroke(i, new BasicStroke(1.5f));
                    }
                    chart.getXYPlot().setRenderer(r);
                    panel.add(panel(chart));
                } catch (ExecutionException e) {
                    panel.add(new JLabel("Cannot read " + spec.file() + ": " + e.getCause().getMessage(),
                            JLabel.CENTER));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                panel.revalidate();
                panel.repaint();
            }
        }.execute();
    }

    private static ChartPanel altitudeChart(XYSeriesCollection data, List<UavResult> uavs) {
        JFreeChart chart = ChartFactory.createXYLineChart("Altitude over time", "time (s)",
                "altitude above home (m)", data, PlotOrientation.VERTICAL, true, true, false);
        style(chart);
        XYPlot plot = chart.getXYPlot();
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, false);
        for (int i = 0; i < data.getSeriesCount(); i++) {
            int id = i < uavs.size() ? uavs.get(i).uav() : i;
            r.setSeriesPaint(i, UavPalette.color(id));
            r.setSeriesStroke(i, new BasicStroke(2f));
        }
        plot.setRenderer(r);
        plot.setBackgroundPaint(PLOT_BACKGROUND);
        plot.setDomainGridlinePaint(GRID);
        plot.setRangeGridlinePaint(GRID);
        plot.setOutlineVisible(false);
        return panel(chart);
    }

    private static ChartPanel radioChart(Map<String, Long> total) {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (var e : total.entrySet()) {
            data.addValue(e.getValue(), "all UAVs", e.getKey());
        }
        JFreeChart chart = ChartFactory.createBarChart("Radio statistics (all UAVs)", null, "messages", data,
                PlotOrientation.HORIZONTAL, false, true, false);
        style(chart);
        CategoryPlot plot = chart.getCategoryPlot();
        BarRenderer r = (BarRenderer) plot.getRenderer();
        r.setBarPainter(new StandardBarPainter());
        r.setShadowVisible(false);
        r.setSeriesPaint(0, new Color(0x3574F0));
        r.setMaximumBarWidth(0.08);
        plot.setBackgroundPaint(PLOT_BACKGROUND);
        plot.setRangeGridlinePaint(GRID);
        plot.setOutlineVisible(false);
        return panel(chart);
    }

    private static void style(JFreeChart chart) {
        chart.setBackgroundPaint(Color.WHITE);
        chart.getTitle().setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
        chart.setAntiAlias(true);
        chart.setTextAntiAlias(true);
    }

    private static ChartPanel panel(JFreeChart chart) {
        ChartPanel p = new ChartPanel(chart, false);
        p.setMouseWheelEnabled(true);
        return p;
    }

    // ---- save and discard ------------------------------------------------------------------------------------

    private void chooseAndSave() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        chooser.setDialogTitle("Save the results into folder");
        if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            saveInto(chooser.getSelectedFile().toPath());
        }
    }

    /**
     * Copies the results folder into {@code parent} (as {@code parent/<folder name>}), in the background; a
     * failure shows its reason in a dialog. Event thread.
     */
    public void saveInto(Path parent) {
        Path target = parent.resolve(folder.getFileName().toString());
        save.setEnabled(false);
        new SwingWorker<Path, Void>() {
            @Override
            protected Path doInBackground() throws IOException {
                if (Files.exists(target)) {
                    throw new FileAlreadyExistsException(target.toString(), null, "already exists");
                }
                copyTree(folder, target);
                return target;
            }

            @Override
            protected void done() {
                save.setEnabled(!discarded);
                try {
                    savedTo = get();
                    save.setToolTipText("Saved to " + savedTo);
                } catch (ExecutionException e) {
                    ErrorDialogs.show(ResultsDialog.this, "Cannot save the results", oneLine(e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    private void confirmAndDiscard() {
        int answer = JOptionPane.showConfirmDialog(this, "Delete the results folder " + folder.toAbsolutePath()
                + "?", "Discard the results", JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE);
        if (answer == JOptionPane.OK_OPTION) {
            discard();
        }
    }

    /** Deletes the results folder in the background, then closes the dialog. Event thread. */
    public void discard() {
        save.setEnabled(false);
        discard.setEnabled(false);
        new SwingWorker<Void, Void>() {
            @Override
            protected Void doInBackground() throws IOException {
                deleteTree(folder);
                return null;
            }

            @Override
            protected void done() {
                try {
                    get();
                    discarded = true;
                    dispose();
                } catch (ExecutionException e) {
                    discard.setEnabled(true);
                    ErrorDialogs.show(ResultsDialog.this, "Cannot delete the results", oneLine(e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    static void copyTree(Path from, Path to) throws IOException {
        List<Path> all;
        try (Stream<Path> s = Files.walk(from)) {
            all = new ArrayList<>(s.toList());
        }
        for (Path p : all) {
            Path dest = to.resolve(from.relativize(p).toString());
            if (Files.isDirectory(p)) {
                Files.createDirectories(dest);
            } else {
                Files.copy(p, dest);
            }
        }
    }

    static void deleteTree(Path root) throws IOException {
        if (!Files.exists(root)) {
            return;
        }
        List<Path> all;
        try (Stream<Path> s = Files.walk(root)) {
            all = new ArrayList<>(s.sorted(Comparator.reverseOrder()).toList());
        }
        for (Path p : all) {
            Files.delete(p);
        }
    }

    private static String oneLine(Throwable e) {
        String m = e.getMessage();
        return m == null || m.isBlank() ? e.getClass().getSimpleName() : m.lines().findFirst().orElse(m);
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
