package org.ardusim.gui;

import java.util.List;
import org.ardusim.gui.map.UavSnapshot;

/** The rows of the UAV status table: one UAV snapshot each, replaced whole by {@link #update(List)}. */
public final class UavTableModel extends UavRowsModel<UavSnapshot> {
    static final String[] COLUMNS = {"UAV", "Latitude", "Longitude", "Alt (m)", "Speed (m/s)", "Heading (°)",
        "Mode", "Battery (%)", "Protocol state"};
    /** Preferred column widths, pixels. */
    static final int[] WIDTHS = {46, 82, 82, 52, 76, 78, 64, 78, 110};
    private static final Class<?>[] TYPES = {Integer.class, Double.class, Double.class, Double.class, Double.class,
        Double.class, String.class, Double.class, String.class};

    public UavTableModel() {
        super(COLUMNS, TYPES, UavSnapshot::id);
    }

    /** Shows these UAVs; keeps the selection and sort when the same UAVs are only updated. Event thread. */
    public void update(List<UavSnapshot> uavs) {
        replaceRows(uavs);
    }

    @Override
    public Object getValueAt(int row, int column) {
        UavSnapshot u = uav(row);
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
