package org.ardusim.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.RowSorter;
import javax.swing.SortOrder;
import javax.swing.SwingConstants;
import javax.swing.Timer;
import javax.swing.table.DefaultTableCellRenderer;
import javax.swing.table.TableRowSorter;
import org.ardusim.gui.map.MapSnapshot;
import org.ardusim.gui.map.MapSource;
import org.ardusim.plot.UavPalette;

/**
 * The UAV status table (id, position, altitude, speed, heading, mode, battery, protocol state), sortable by any
 * column, refreshed from the same {@link MapSource} as the map at a bounded rate ({@value #REFRESH_MS} ms) and
 * only when a new snapshot was published. Event thread only.
 */
public final class UavStatusPanel extends JPanel {
    /** Refresh period: 4 Hz, plenty for reading numbers. */
    public static final int REFRESH_MS = 250;

    private final UavTableModel model = new UavTableModel();
    private final JTable table = new JTable(model);
    private final Timer refresh;
    private final JLabel summary = new JLabel(" ");
    private MapSource source;
    private long shownVersion = -1;
    private MapSnapshot shown;

    public UavStatusPanel(MapSource source) {
        super(new BorderLayout());
        this.source = Objects.requireNonNull(source, "source");
        table.setName("uavTable");
        table.setAutoCreateRowSorter(false);
        TableRowSorter<UavTableModel> sorter = new TableRowSorter<>(model);
        sorter.setSortsOnUpdates(true);
        sorter.setSortKeys(List.of(new RowSorter.SortKey(0, SortOrder.ASCENDING)));
        table.setRowSorter(sorter);
        table.setFillsViewportHeight(true);
        table.setDefaultRenderer(Double.class, new NumberRenderer());
        table.getColumnModel().getColumn(0).setCellRenderer(new IdRenderer());
        for (int c = 0; c < UavTableModel.WIDTHS.length; c++) {
            table.getColumnModel().getColumn(c).setPreferredWidth(UavTableModel.WIDTHS[c]);
        }
        table.setAutoResizeMode(JTable.AUTO_RESIZE_LAST_COLUMN);
        add(new JScrollPane(table), BorderLayout.CENTER);
        summary.putClientProperty("FlatLaf.styleClass", "small");
        add(summary, BorderLayout.SOUTH);
        refresh = new Timer(REFRESH_MS, e -> pull());
        refresh.setCoalesce(true);
    }

    /** Reads from another source from now on. */
    public void setSource(MapSource newSource) {
        source = Objects.requireNonNull(newSource, "source");
        shownVersion = -1;
        pull();
    }

    /** Refreshes now if a new snapshot was published (the timer calls this while the panel shows). */
    public void pull() {
        MapSnapshot s = source.latest();
        if (s == shown && s.version() == shownVersion) {
            return;
        }
        shown = s;
        shownVersion = s.version();
        model.update(s.uavs());
        long flying = s.uavs().stream().filter(u -> u.altM() > 0.5).count();
        summary.setText(String.format(Locale.ROOT, " %d UAVs, %d in the air", s.uavs().size(), flying));
    }

    public JTable table() {
        return table;
    }

    public UavTableModel model() {
        return model;
    }

    @Override
    public void addNotify() {
        super.addNotify();
        refresh.start();
        pull();
    }

    @Override
    public void removeNotify() {
        refresh.stop();
        super.removeNotify();
    }

    /** Numbers right-aligned with sensible decimals: 6 (10 cm) for degrees of latitude/longitude, 1 otherwise. */
    private static final class NumberRenderer extends DefaultTableCellRenderer {
        NumberRenderer() {
            setHorizontalAlignment(SwingConstants.RIGHT);
        }

        @Override
        public Component getTableCellRendererComponent(JTable t, Object value, boolean selected, boolean focus,
                int row, int column) {
            super.getTableCellRendererComponent(t, value, selected, focus, row, column);
            int modelColumn = t.convertColumnIndexToModel(column);
            if (value instanceof Double d) {
                setText(String.format(Locale.ROOT, modelColumn == 1 || modelColumn == 2 ? "%.6f" : "%.1f", d));
            } else if (value == null) {
                setText("–");
            }
            return this;
        }
    }

    /** The UAV id beside a swatch of its map colour. */
    private static final class IdRenderer extends DefaultTableCellRenderer {
        @Override
        public Component getTableCellRendererComponent(JTable t, Object value, boolean selected, boolean focus,
                int row, int column) {
            super.getTableCellRendererComponent(t, value, selected, focus, row, column);
            int id = value instanceof Integer i ? i : 0;
            setIcon(new javax.swing.Icon() {
                @Override
                public void paintIcon(Component c, java.awt.Graphics g, int x, int y) {
                    g.setColor(UavPalette.color(id));
                    g.fillRoundRect(x, y + 1, 10, 10, 4, 4);
                }

                @Override
                public int getIconWidth() {
                    return 10;
                }

                @Override
                public int getIconHeight() {
                    return 12;
                }
            });
            setIconTextGap(6);
            return this;
        }
    }
}
