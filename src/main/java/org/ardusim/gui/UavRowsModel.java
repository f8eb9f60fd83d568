package org.ardusim.gui;

import java.util.List;
import java.util.function.ToIntFunction;
import javax.swing.table.AbstractTableModel;

/**
 * A table of UAVs, one row each, replaced whole at every refresh: when the same UAVs come back in the same
 * order only their cells are updated, so the selection and the sort survive. Event thread only. Subclasses give
 * the cells ({@link #getValueAt}).
 *
 * @param <T> what a row shows of one UAV
 */
abstract class UavRowsModel<T> extends AbstractTableModel {
    private final String[] columns;
    private final Class<?>[] types;
    private final ToIntFunction<T> idOf;
    private List<T> rows = List.of();

    UavRowsModel(String[] columns, Class<?>[] types, ToIntFunction<T> idOf) {
        if (columns.length != types.length) {
            throw new IllegalArgumentException(columns.length + " columns, " + types.length + " types");
        }
        this.columns = columns.clone();
        this.types = types.clone();
        this.idOf = idOf;
    }

    /** Replaces the rows. */
    void replaceRows(List<T> uavs) {
        List<T> old = rows;
        rows = List.copyOf(uavs);
        if (old.size() == rows.size() && sameIds(old, rows)) {
            if (!rows.isEmpty()) {
                fireTableRowsUpdated(0, rows.size() - 1);
            }
        } else {
            fireTableDataChanged();
        }
    }

    private boolean sameIds(List<T> a, List<T> b) {
        for (int i = 0; i < a.size(); i++) {
            if (idOf.applyAsInt(a.get(i)) != idOf.applyAsInt(b.get(i))) {
                return false;
            }
        }
        return true;
    }

    /** The UAV of a model row. */
    public T uav(int row) {
        return rows.get(row);
    }

    /** The model row of UAV {@code id}, or -1. */
    public int rowOf(int id) {
        for (int i = 0; i < rows.size(); i++) {
            if (idOf.applyAsInt(rows.get(i)) == id) {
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
        return columns.length;
    }

    @Override
    public String getColumnName(int column) {
        return columns[column];
    }

    @Override
    public Class<?> getColumnClass(int column) {
        return types[column];
    }
}
