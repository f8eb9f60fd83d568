package org.ardusim.gui;

import java.util.List;
import javax.swing.table.AbstractTableModel;
import org.ardusim.experiment.remote.HeardUav;
import org.ardusim.experiment.remote.UavStatus;

/**
 * The rows of the companion's UAV table: one heard UAV each (its last status and how long ago it came), replaced
 * whole by {@link #update}. Event thread only.
 */
public final class CompanionTableModel extends AbstractTableModel {
    static final String[] COLUMNS = {"UAV", "State", "Mode", "Armed", "Latitude", "Longitude", "Alt (m)",
        "Battery (%)", "Protocol state", "Last seen (s)"};
    /** Preferred column widths, pixels. */
    static final int[] WIDTHS = {42, 134, 66, 50, 86, 86, 56, 76, 118, 96};
    private static final Class<?>[] TYPES = {Integer.class, String.class, String.class, String.class, Double.class,
        Double.class, Double.class, Double.class, String.class, Double.class};

    private List<HeardUav> rows = List.of();
    private long nowNanos;

    /** Shows these UAVs as of {@code now} ({@link System#nanoTime()}); keeps the selection when the ids stay. */
    public void update(List<HeardUav> uavs, long now) {
        List<HeardUav> old = rows;
        rows = List.copyOf(uavs);
        nowNanos = now;
        if (old.size() == rows.size() && sameIds(old, rows)) {
            if (!rows.isEmpty()) {
                fireTableRowsUpdated(0, rows.size() - 1);
            }
        } else {
            fireTableDataChanged();
        }
    }

    private static boolean sameIds(List<HeardUav> a, List<HeardUav> b) {
        for (int i = 0; i < a.size(); i++) {
            if (a.get(i).status().uavId() != b.get(i).status().uavId()) {
                return false;
            }
        }
        return true;
    }

    /** The UAV of a model row. */
    public HeardUav uav(int row) {
        return rows.get(row);
    }

    /** Whether the UAV of a model row has been silent longer than {@link CompanionRules#SILENT_AFTER_S}. */
    public boolean silent(int row) {
        return !CompanionRules.present(rows.get(row), nowNanos);
    }

    /** The model row of UAV {@code id}, or -1. */
    public int rowOf(int id) {
        for (int i = 0; i < rows.size(); i++) {
            if (rows.get(i).status().uavId() == id) {
                return i;
            }
        }
        return -1;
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
        HeardUav h = rows.get(row);
        UavStatus u = h.status();
        return switch (column) {
            case 0 -> u.uavId();
            case 1 -> u.state();
            case 2 -> u.mode();
            case 3 -> u.armed() ? "armed" : "–";
            case 4 -> finite(u.latDeg());
            case 5 -> finite(u.lonDeg());
            case 6 -> finite(u.altRelM());
            case 7 -> u.batteryPercent() < 0 ? null : finite(u.batteryPercent());
            case 8 -> u.protocolState();
            case 9 -> Math.max(0, h.secondsSinceSeen(nowNanos));
            default -> throw new IndexOutOfBoundsException(column);
        };
    }

    private static Double finite(double v) {
        return Double.isFinite(v) ? v : null;
    }
}
