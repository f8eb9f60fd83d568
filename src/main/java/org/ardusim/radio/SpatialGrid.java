package org.ardusim.radio;

import java.util.HashMap;
import java.util.Map;
import java.util.function.IntConsumer;

/**
 * A horizontal uniform grid of UAV positions, rebuilt from time to time, that yields a superset
 * of the UAVs within a radius of a point. UAVs move between rebuilds, so the grid is built with
 * cells of {@code radius + slack}: as long as no UAV moved more than {@code slack} since the last
 * rebuild, the 3 × 3 cells around a point contain every UAV within {@code radius} of it. Callers
 * check exact distances on current positions. Not thread-safe: used under the medium's lock.
 *
 * <p>Cost: a rebuild is O(n); a query is O(UAVs in 9 cells).
 */
final class SpatialGrid {

    private final int uavCount;
    private final double cellM;
    private final Map<Long, int[]> cells = new HashMap<>();
    private final double[] xyz = new double[3];

    SpatialGrid(int uavCount, double cellM) {
        this.uavCount = uavCount;
        this.cellM = cellM;
    }

    void rebuild(PositionSource positions) {
        cells.clear();
        Map<Long, int[]> counts = new HashMap<>();
        long[] keyOf = new long[uavCount];
        for (int i = 0; i < uavCount; i++) {
            positions.positionM(i, xyz);
            long key = key(cell(xyz[0]), cell(xyz[1]));
            keyOf[i] = key;
            counts.computeIfAbsent(key, k -> new int[1])[0]++;
        }
        Map<Long, int[]> fill = new HashMap<>();
        for (Map.Entry<Long, int[]> e : counts.entrySet()) {
            cells.put(e.getKey(), new int[e.getValue()[0]]);
            fill.put(e.getKey(), new int[1]);
        }
        for (int i = 0; i < uavCount; i++) {
            int[] at = fill.get(keyOf[i]);
            cells.get(keyOf[i])[at[0]++] = i;
        }
    }

    /** Calls {@code action} for every UAV in the 3 × 3 cells around (x, y). */
    void forEachNear(double xM, double yM, IntConsumer action) {
        long cx = cell(xM);
        long cy = cell(yM);
        for (long dx = -1; dx <= 1; dx++) {
            for (long dy = -1; dy <= 1; dy++) {
                int[] ids = cells.get(key(cx + dx, cy + dy));
                if (ids != null) {
                    for (int id : ids) {
                        action.accept(id);
                    }
                }
            }
        }
    }

    private long cell(double m) {
        return (long) Math.floor(m / cellM);
    }

    private static long key(long cx, long cy) {
        return (cx << 32) ^ (cy & 0xffff_ffffL);
    }
}
