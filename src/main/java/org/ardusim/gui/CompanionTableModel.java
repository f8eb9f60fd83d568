package org.ardusim.gui;

import java.util.List;
import org.ardusim.experiment.remote.CompanionRules;
import org.ardusim.experiment.remote.HeardUav;
import org.ardusim.experiment.remote.UavStatus;

/**
 * The rows of the companion's UAV table: one heard UAV each (its last status and how long ago it came), replaced
 * whole by {@link #update}. Event thread only.
 */
public final class CompanionTableModel extends UavRowsModel<HeardUav> {
    static final String[] COLUMNS = {"UAV", "State", "Mode", "Armed", "Latitude", "Longitude", "Alt (m)",
        "Battery (%)", "Protocol state", "Last seen (s)"};
    /** Preferred column widths, pixels. */
    static final int[] WIDTHS = {42, 134, 66, 50, 86, 86, 56, 76, 118, 96};
    private static final Class<?>[] TYPES = {Integer.class, String.class, String.class, String.class, Double.class,
        Double.class, Double.class, Double.class, String.class, Double.class};

    private long nowNanos;

    public CompanionTableModel() {
        super(COLUMNS, TYPES, h -> h.status().uavId());
    }

    /** Shows these UAVs as of {@code now} ({@link System#nanoTime()}); keeps the selection when the ids stay. */
    public void update(List<HeardUav> uavs, long now) {
        nowNanos = now;
        replaceRows(uavs);
    }

    /** Whether the UAV of a model row has been silent longer than {@link CompanionRules#SILENT_AFTER_S}. */
    public boolean silent(int row) {
        return !CompanionRules.present(uav(row), nowNanos);
    }

    @Override
    public Object getValueAt(int row, int column) {
        HeardUav h = uav(row);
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
