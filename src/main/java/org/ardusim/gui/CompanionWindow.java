package org.ardusim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.OptionalInt;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JScrollPane;
import javax.swing.JSeparator;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.RowSorter;
import javax.swing.SortOrder;
import javax.swing.SwingConstants;
import javax.swing.SwingWorker;
import javax.swing.Timer;
import javax.swing.UIManager;
import javax.swing.WindowConstants;
import javax.swing.table.DefaultTableCellRenderer;
import javax.swing.table.TableRowSorter;
import org.ardusim.experiment.remote.CommandTicket;
import org.ardusim.experiment.remote.CompanionRules;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.experiment.remote.ControlCommand;
import org.ardusim.experiment.remote.HeardUav;
import org.ardusim.experiment.remote.UavStatus;
import org.ardusim.gui.map.LatestSnapshot;
import org.ardusim.gui.map.LiveMapModel;
import org.ardusim.gui.map.MapSnapshot;
import org.ardusim.gui.map.MapView;
import org.ardusim.gui.map.TileSource;
import org.ardusim.gui.map.UavSnapshot;
import org.ardusim.mission.geo.EnuPoint;
import org.ardusim.mission.geo.GeoPoint;
import org.ardusim.mission.geo.LocalFrame;

/**
 * The PC companion's window: the simulator's map with the UAVs the station hears, their table (silent ones
 * greyed), "Setup all" and "Start all" (enabled by {@link CompanionRules}), the emergency actions on the
 * selected UAV or on all of them, each confirmed first, and a status line with the last command's
 * acknowledgements. Reads the station every {@value #REFRESH_MS} ms on the event thread; commands are sent
 * there too (sending does not block) and their acknowledgements awaited on SwingWorker threads. Closing the
 * window closes the station.
 */
public final class CompanionWindow extends JFrame {
    /** Refresh period of the table, the map's content and the buttons. */
    public static final int REFRESH_MS = 250;
    private static final Color SILENT = new Color(150, 150, 150);

    private final CompanionStation station;
    private final Runnable onClosed;
    private final CompanionTableModel model = new CompanionTableModel();
    private final JTable table = new JTable(model);
    private final MapView map;
    private final LatestSnapshot noPosition = new LatestSnapshot(MapSnapshot.empty(GeoPoint.of(0, 0)));
    private LiveMapModel live;
    private LocalFrame frame;
    private final JButton setupAll = button("Setup all", "setupAll");
    private final JButton startAll = button("Start all", "startAll");
    private final JRadioButton targetSelected = new JRadioButton("Selected UAV", true);
    private final JRadioButton targetAll = new JRadioButton("All UAVs");
    private final JButton land = button("Land", "land");
    private final JButton rtl = button("RTL", "rtl");
    private final JButton recover = button("Recover control", "recover");
    private final JLabel heard = new JLabel(" ");
    private final JLabel status = new JLabel("No command sent yet");
    private final Timer refresh;
    private final List<SwingWorker<?, ?>> waiting = new ArrayList<>();
    private CommandTicket lastTicket;
    private long shownVersion = Long.MIN_VALUE;
    private boolean closed;

    /**
     * @param station  the companion's station; the window closes it when it closes
     * @param where    what the title names ("192.168.1.255:14651")
     * @param tiles    the map's tiles
     * @param onClosed called (event thread) once the window is closed and the station with it
     */
    public CompanionWindow(CompanionStation station, String where, TileSource tiles, Runnable onClosed) {
        super("ArduSim companion — " + where);
        this.station = Objects.requireNonNull(station, "station");
        this.onClosed = Objects.requireNonNull(onClosed, "onClosed");
        map = new MapView(noPosition, tiles);
        map.setName("map");

        table.setName("uavTable");
        TableRowSorter<CompanionTableModel> sorter = new TableRowSorter<>(model);
        sorter.setSortsOnUpdates(true);
        sorter.setSortKeys(List.of(new RowSorter.SortKey(0, SortOrder.ASCENDING)));
        table.setRowSorter(sorter);
        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setFillsViewportHeight(true);
        SilentAwareRenderer renderer = new SilentAwareRenderer();
        table.setDefaultRenderer(Object.class, renderer);
        table.setDefaultRenderer(String.class, renderer);
        table.setDefaultRenderer(Integer.class, renderer);
        table.setDefaultRenderer(Double.class, renderer);
        for (int c = 0; c < CompanionTableModel.WIDTHS.length; c++) {
            table.getColumnModel().getColumn(c).setPreferredWidth(CompanionTableModel.WIDTHS[c]);
        }
        table.setAutoResizeMode(JTable.AUTO_RESIZE_LAST_COLUMN);
        table.getSelectionModel().addListSelectionListener(e -> updateButtons());

        setupAll.setToolTipText("Send SETUP to every UAV heard: enabled when all of them are WAITING_SETUP");
        startAll.setToolTipText("Send START to every UAV heard: enabled when all of them are READY_TO_START");
        land.setToolTipText("Stop the protocol and land where it is");
        rtl.setToolTipText("Stop the protocol and return to launch");
        recover.setToolTipText("Stop the protocol and release the RC overrides: the pilot's transmitter flies it");
        targetSelected.setName("targetSelected");
        targetAll.setName("targetAll");
        ButtonGroup whom = new ButtonGroup();
        whom.add(targetSelected);
        whom.add(targetAll);
        targetSelected.addActionListener(e -> updateButtons());
        targetAll.addActionListener(e -> updateButtons());
        setupAll.addActionListener(e -> send(ControlCommand.SETUP, OptionalInt.empty()));
        startAll.addActionListener(e -> send(ControlCommand.START, OptionalInt.empty()));
        land.addActionListener(e -> emergency(ControlCommand.LAND));
        rtl.addActionListener(e -> emergency(ControlCommand.RTL));
        recover.addActionListener(e -> emergency(ControlCommand.RECOVER_CONTROL));

        JPanel controls = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 4));
        controls.add(setupAll);
        controls.add(startAll);
        controls.add(new JSeparator(SwingConstants.VERTICAL));
        JLabel emergencyLabel = new JLabel("Emergency:");
        emergencyLabel.setFont(emergencyLabel.getFont().deriveFont(Font.BOLD));
        controls.add(emergencyLabel);
        controls.add(targetSelected);
        controls.add(targetAll);
        controls.add(land);
        controls.add(rtl);
        controls.add(recover);

        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, map, new JScrollPane(table));
        split.setResizeWeight(0.5);
        JPanel south = new JPanel(new BorderLayout(12, 0));
        south.setBorder(BorderFactory.createEmptyBorder(3, 8, 3, 8));
        status.setName("status");
        heard.setName("heard");
        south.add(status, BorderLayout.CENTER);
        south.add(heard, BorderLayout.EAST);
        getContentPane().add(controls, BorderLayout.NORTH);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(south, BorderLayout.SOUTH);
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        setSize(1400, 820);
        split.setDividerLocation(1400 - 880);
        setLocationByPlatform(true);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                shutdown();
            }
        });
        refresh = new Timer(REFRESH_MS, e -> refresh());
        refresh.setCoalesce(true);
        refresh.start();
        refresh();
    }

    private static JButton button(String text, String name) {
        JButton b = new JButton(text);
        b.setName(name);
        return b;
    }

    // ---- reading the station ------------------------------------------------------------------------------

    /** Reads the station now (the timer does it every {@value #REFRESH_MS} ms). */
    public void refresh() {
        if (closed) {
            return;
        }
        long now = System.nanoTime();
        long version = station.version();
        List<HeardUav> uavs = station.uavs();
        model.update(uavs, now);
        if (version != shownVersion) {
            shownVersion = version;
            publishMap(uavs);
        }
        long present = CompanionRules.present(uavs, now).size();
        heard.setText(uavs.isEmpty() ? "No UAV heard yet" : String.format(Locale.ROOT, "%d UAV%s heard, %d silent",
                uavs.size(), uavs.size() == 1 ? "" : "s", uavs.size() - present));
        updateButtons();
    }

    private void publishMap(List<HeardUav> uavs) {
        for (HeardUav h : uavs) {
            UavStatus s = h.status();
            if (!validPosition(s)) {
                continue;
            }
            if (live == null) {
                GeoPoint origin = GeoPoint.of(s.latDeg(), s.lonDeg());
                frame = new LocalFrame(origin);
                live = new LiveMapModel(origin, List.of(), MapSnapshot.Wind.CALM, 0);
                map.setSource(live);
            }
            double alt = Double.isFinite(s.altRelM()) ? s.altRelM() : 0;
            EnuPoint p = frame.toEnu(GeoPoint.of(s.latDeg(), s.lonDeg()));
            live.update(new UavSnapshot(s.uavId(), s.latDeg(), s.lonDeg(), p.eastM(), p.northM(), alt,
                    finiteOr(s.speedMps(), 0), finiteOr(s.headingDeg(), 0), Objects.requireNonNullElse(s.mode(), ""),
                    s.batteryPercent(), Objects.requireNonNullElse(s.protocolState(), ""), false));
        }
        if (live != null) {
            live.publish();
        }
    }

    private static boolean validPosition(UavStatus s) {
        return Double.isFinite(s.latDeg()) && Double.isFinite(s.lonDeg()) && Math.abs(s.latDeg()) <= 90
                && Math.abs(s.lonDeg()) <= 180;
    }

    private static double finiteOr(double v, double otherwise) {
        return Double.isFinite(v) ? v : otherwise;
    }

    private void updateButtons() {
        long now = System.nanoTime();
        List<HeardUav> uavs = new ArrayList<>();
        for (int i = 0; i < model.getRowCount(); i++) {
            uavs.add(model.uav(i));
        }
        setupAll.setEnabled(!closed && CompanionRules.setupAllowed(uavs, now));
        startAll.setEnabled(!closed && CompanionRules.startAllowed(uavs, now));
        boolean target = !closed && !uavs.isEmpty() && (targetAll.isSelected() || selectedUav().isPresent());
        land.setEnabled(target);
        rtl.setEnabled(target);
        recover.setEnabled(target);
    }

    /** The id of the UAV selected in the table. */
    private OptionalInt selectedUav() {
        int view = table.getSelectedRow();
        if (view < 0) {
            return OptionalInt.empty();
        }
        return OptionalInt.of(model.uav(table.convertRowIndexToModel(view)).status().uavId());
    }

    // ---- commands -----------------------------------------------------------------------------------------

    private void emergency(ControlCommand c) {
        OptionalInt target = targetAll.isSelected() ? OptionalInt.empty() : selectedUav();
        if (targetSelected.isSelected() && target.isEmpty()) {
            return;
        }
        int heardCount = model.getRowCount();
        String go = confirmButton(c);
        Object[] options = {go, "Cancel"};
        int answer = JOptionPane.showOptionDialog(this, CompanionRules.confirmMessage(c, target, heardCount),
                CompanionRules.confirmTitle(c, target, heardCount), JOptionPane.DEFAULT_OPTION,
                JOptionPane.WARNING_MESSAGE, null, options, options[1]);
        if (answer == 0) {
            send(c, target);
        } else {
            status.setText(CompanionRules.name(c) + ": not sent (cancelled)");
        }
    }

    /** The confirmation dialog's button that sends the emergency. */
    static String confirmButton(ControlCommand c) {
        return switch (c) {
            case LAND -> "Land";
            case RTL -> "RTL";
            case RECOVER_CONTROL -> "Recover control";
            default -> "Send";
        };
    }

    private void send(ControlCommand c, OptionalInt target) {
        CommandTicket ticket;
        try {
            ticket = station.send(c, target);
        } catch (IllegalStateException e) {
            status.setText(CompanionRules.name(c) + ": not sent: " + e.getMessage());
            ErrorDialogs.show(this, "Cannot send " + CompanionRules.name(c), e.getMessage());
            return;
        }
        lastTicket = ticket;
        status.setText(CompanionRules.sent(ticket));
        SwingWorker<Void, Void> w = new SwingWorker<>() {
            @Override
            protected Void doInBackground() throws InterruptedException {
                ticket.awaitComplete(CompanionRules.ACK_WAIT);
                return null;
            }

            @Override
            protected void done() {
                waiting.remove(this);
                if (!isCancelled() && ticket == lastTicket) {
                    status.setText(CompanionRules.acknowledgements(ticket));
                }
            }
        };
        waiting.add(w);
        w.execute();
    }

    private void shutdown() {
        if (closed) {
            return;
        }
        closed = true;
        refresh.stop();
        for (SwingWorker<?, ?> w : List.copyOf(waiting)) {
            w.cancel(true);
        }
        map.dispose();
        try {
            station.close();
        } finally {
            onClosed.run();
        }
    }

    // ---- for tests and screenshots ------------------------------------------------------------------------

    public MapView map() {
        return map;
    }

    public JTable table() {
        return table;
    }

    public CompanionTableModel model() {
        return model;
    }

    /** The status line: the last command and its acknowledgements. */
    public String statusText() {
        return status.getText();
    }

    /** Whether the window was closed (and the station with it). */
    public boolean closed() {
        return closed;
    }

    /** Selects the row of UAV {@code id} in the table (and "Selected UAV"). */
    public void selectUav(int id) {
        int row = model.rowOf(id);
        if (row < 0) {
            throw new IllegalArgumentException("UAV " + id + " is not in the table");
        }
        int view = table.convertRowIndexToView(row);
        table.setRowSelectionInterval(view, view);
        targetSelected.setSelected(true);
        updateButtons();
    }

    /** Renders silent UAVs' rows grey and italic, numbers right-aligned with sensible decimals. */
    private final class SilentAwareRenderer extends DefaultTableCellRenderer {
        @Override
        public Component getTableCellRendererComponent(JTable t, Object value, boolean selected, boolean focus,
                int row, int column) {
            super.getTableCellRendererComponent(t, value, selected, focus, row, column);
            int modelRow = t.convertRowIndexToModel(row);
            int modelColumn = t.convertColumnIndexToModel(column);
            boolean silent = model.silent(modelRow);
            if (value instanceof Double d) {
                setHorizontalAlignment(SwingConstants.RIGHT);
                setText(String.format(Locale.ROOT, modelColumn == 4 || modelColumn == 5 ? "%.6f" : "%.1f", d));
            } else if (value instanceof Integer) {
                setHorizontalAlignment(SwingConstants.RIGHT);
            } else {
                setHorizontalAlignment(SwingConstants.LEFT);
                if (value == null || "".equals(value)) {
                    setText("–");
                }
            }
            if (modelColumn == 9 && silent) {
                setText(getText() + " silent");
            }
            Font f = t.getFont();
            setFont(silent ? f.deriveFont(Font.ITALIC) : f);
            if (!selected) {
                setForeground(silent ? SILENT : UIManager.getColor("Table.foreground"));
            }
            return this;
        }
    }
}
