package org.ardusim.gui;

import java.util.List;
import javax.swing.table.AbstractTableModel;
import org.ardusim.gui.map.UavSnapshot;

/** The rows of the UAV status table: one UAV snapshot each, replaced whole by {@link #update(List)}. */
public final class UavTableModel extends AbstractTableModel {
    static final String[] COLUMNS = {"UAV", "Latitude", "Longitude", "Alt (m)", "Speed (m/s)", "Heading (°)",
        "Mode", "Battery (%)", "Protocol state"};
    /** Preferred column widths, pixels. */
    static final int[] WIDTHS = {46, 82, 82, 52, 76, 78, 64, 78, 110};
    private static final Class<?>[] TYPES = {Integer.class, Double.class, Double.class, Double.class, Double.class,
        Double.class, String.class, Double.class, String.class};

    private List<UavSnapshot> rows = List.of();

    /** Shows these UAVs; keeps the selection and sort when the same UAVs are only updated. Event thread. */
    public void update(List<UavSnapshot> uavs) {
        List<UavSnapshot> old = rows;
        rows = List.copyOf(uavs);
        if (old.size() == rows.size() && sameIds(old, rows)) {
            if (!rows.isEmpty()) {
                fireTableRowsUpdated(0, rows.size() - 1);
            }
        } else {
            fireTableDataChanged();
        }
    }

    private static boolean sameIds(List<UavSnapshot> a, List<UavSnapshot> b) {
        for (int i = 0; i < a.size(); i++) {
            if (a.get(i).id() != b.get(i).id()) {
                return false;
            }
        }
        return true;
    }

    /** The UAV of a model row. */
    public UavSnapshot uav(int row) {
        return rows.get(row);
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }

    @Override
    public int getColumnCount() {
        return COLUMNS.length;
    }

    @Override
    public String getColumnName(int column) {
        return COLUMNS[column];
    }

    @Override
    public Class<?> getColumnClass(int column) {
        return TYPES[column];
    }

    @Override
    public Object getValueAt(int row, int column) {
        UavSnapshot u = rows.get(row);
        return switch (column) {
            case 0 -> u.id();
            case 1 -> u.latDeg();
            case 2 -> u.lonDeg();
            case 3 -> u.altM();
            case 4 -> u.speedMps();
            case 5 -> u.headingDeg();
            case 6 -> u.mode();
            case 7 -> u.batteryPercent() < 0 ? null : u.batteryPercent();
            case 8 -> u.protocolState();
            default -> throw new IndexOutOfBoundsException(column);
        };
    }
}
