package org.ardusim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.Font;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.TreeSet;
import javax.swing.AbstractListModel;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollBar;
import javax.swing.JScrollPane;
import javax.swing.Timer;

/**
 * The log pane: the lines of a {@link GuiLogAppender}, filtered by minimum level and by UAV, newest at the
 * bottom (it follows the end unless scrolled up). Drained on the event thread every {@value #REFRESH_MS} ms;
 * keeps the last {@value #MAX_LINES} lines.
 */
public final class LogPane extends JPanel {
    public static final int REFRESH_MS = 200;
    static final int MAX_LINES = 20_000;
    private static final String ALL_UAVS = "All UAVs";
    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("HH:mm:ss.SSS")
            .withZone(ZoneId.systemDefault());

    private final GuiLogAppender appender;
    private final List<LogEntry> all = new ArrayList<>();
    private final Model model = new Model();
    private final JList<LogEntry> list = new JList<>(model);
    private final JComboBox<String> level = new JComboBox<>(new String[] {"TRACE", "DEBUG", "INFO", "WARN",
        "ERROR"});
    private final JComboBox<String> uav = new JComboBox<>(new String[] {ALL_UAVS});
    private final TreeSet<Integer> uavsSeen = new TreeSet<>();
    private final JScrollPane scroll = new JScrollPane(list);
    private final Timer refresh;
    private int minSeverity = 2;
    private Integer uavFilter;

    public LogPane(GuiLogAppender appender) {
        super(new BorderLayout());
        this.appender = Objects.requireNonNull(appender, "appender");
        JPanel bar = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 2));
        bar.add(new JLabel("Level ≥"));
        level.setSelectedItem("INFO");
        level.setName("log.level");
        level.addActionListener(e -> {
            minSeverity = level.getSelectedIndex();
            refilter();
        });
        bar.add(level);
        uav.setName("log.uav");
        uav.addActionListener(e -> {
            Object v = uav.getSelectedItem();
            uavFilter = v == null || ALL_UAVS.equals(v) ? null : Integer.valueOf(v.toString().substring(4));
            refilter();
        });
        bar.add(uav);
        add(bar, BorderLayout.NORTH);
        list.setName("log.lines");
        list.setCellRenderer(new Renderer());
        list.setFont(new Font(Font.MONOSPACED, Font.PLAIN, list.getFont().getSize()));
        list.setPrototypeCellValue(new LogEntry(0, "INFO", "x", "x".repeat(80), java.util.OptionalInt.empty()));
        add(scroll, BorderLayout.CENTER);
        refresh = new Timer(REFRESH_MS, e -> drain());
        refresh.setCoalesce(true);
    }

    /** Takes the queued lines now (the timer does it while the pane shows). */
    public void drain() {
        List<LogEntry> fresh = new ArrayList<>();
        appender.drainTo(fresh);
        if (fresh.isEmpty()) {
            return;
        }
        JScrollBar bar = scroll.getVerticalScrollBar();
        boolean atEnd = bar.getValue() + bar.getVisibleAmount() >= bar.getMaximum() - 4;
        all.addAll(fresh);
        boolean trimmed = false;
        if (all.size() > MAX_LINES) {
            all.subList(0, all.size() - MAX_LINES).clear();
            trimmed = true;
        }
        for (LogEntry e : fresh) {
            if (e.uavId().isPresent() && uavsSeen.add(e.uavId().getAsInt())) {
                rebuildUavChoices();
            }
        }
        if (trimmed) {
            refilter();
        } else {
            List<LogEntry> shown = new ArrayList<>();
            for (LogEntry e : fresh) {
                if (accepts(e)) {
                    shown.add(e);
                }
            }
            model.append(shown);
        }
        if (atEnd && model.getSize() > 0) {
            list.ensureIndexIsVisible(model.getSize() - 1);
        }
    }

    /** Lines shown now (after the filters). */
    public List<LogEntry> shownLines() {
        return List.copyOf(model.rows);
    }

    /** Sets the filters: minimum level name and UAV id (null for all). */
    public void setFilter(String minLevel, Integer uavId) {
        level.setSelectedItem(minLevel);
        uavFilter = uavId;
        if (uavId != null) {
            uavsSeen.add(uavId);
            rebuildUavChoices();
            uav.setSelectedItem("UAV " + uavId);
        } else {
            uav.setSelectedItem(ALL_UAVS);
        }
        refilter();
    }

    private void rebuildUavChoices() {
        Object selected = uav.getSelectedItem();
        ActionListenerGuard.run(uav, () -> {
            uav.removeAllItems();
            uav.addItem(ALL_UAVS);
            for (int id : uavsSeen) {
                uav.addItem("UAV " + id);
            }
            uav.setSelectedItem(selected);
        });
    }

    private boolean accepts(LogEntry e) {
        return e.severity() >= minSeverity
                && (uavFilter == null || (e.uavId().isPresent() && e.uavId().getAsInt() == uavFilter));
    }

    private void refilter() {
        List<LogEntry> shown = new ArrayList<>();
        for (LogEntry e : all) {
            if (accepts(e)) {
                shown.add(e);
            }
        }
        model.replace(shown);
    }

    @Override
    public void addNotify() {
        super.addNotify();
        refresh.start();
    }

    @Override
    public void removeNotify() {
        refresh.stop();
        super.removeNotify();
    }

    /** Runs a change of a combo's items without firing its action listeners. */
    private static final class ActionListenerGuard {
        static void run(JComboBox<String> combo, Runnable change) {
            var listeners = combo.getActionListeners();
            for (var l : listeners) {
                combo.removeActionListener(l);
            }
            try {
                change.run();
            } finally {
                for (var l : listeners) {
                    combo.addActionListener(l);
                }
            }
        }
    }

    private static final class Model extends AbstractListModel<LogEntry> {
        private List<LogEntry> rows = new ArrayList<>();

        void append(List<LogEntry> more) {
            if (more.isEmpty()) {
                return;
            }
            int from = rows.size();
            rows.addAll(more);
            fireIntervalAdded(this, from, rows.size() - 1);
        }

        void replace(List<LogEntry> newRows) {
            int old = rows.size();
            rows = newRows;
            if (old > 0) {
                fireIntervalRemoved(this, 0, old - 1);
            }
            if (!rows.isEmpty()) {
                fireIntervalAdded(this, 0, rows.size() - 1);
            }
        }

        @Override
        public int getSize() {
            return rows.size();
        }

        @Override
        public LogEntry getElementAt(int index) {
            return rows.get(index);
        }
    }

    private static final class Renderer extends DefaultListCellRenderer {
        @Override
        public Component getListCellRendererComponent(JList<?> l, Object value, int index, boolean selected,
                boolean focus) {
            LogEntry e = (LogEntry) value;
            String logger = e.logger().substring(e.logger().lastIndexOf('.') + 1);
            String text = TIME.format(Instant.ofEpochMilli(e.timeMillis())) + " " + String.format("%-5s", e.level())
                    + " " + logger + " - " + e.message();
            super.getListCellRendererComponent(l, text, index, selected, focus);
            if (!selected) {
                setForeground(e.severity() >= 4 ? new Color(0xC62828) : e.severity() == 3 ? new Color(0xB26A00)
                        : e.severity() <= 1 ? Color.GRAY : l.getForeground());
            }
            return this;
        }
    }
}
