package org.ardusim.plot;

import java.util.Arrays;

/**
 * A growing list of (x, y) points in two primitive arrays: one line of a chart (a UAV's altitude over time, its
 * lag at each mark). Not thread-safe; the chart code only reads it.
 */
public final class Points {
    private double[] x;
    private double[] y;
    private int size;

    public Points() {
        this(16);
    }

    public Points(int capacity) {
        x = new double[Math.max(1, capacity)];
        y = new double[Math.max(1, capacity)];
    }

    /** Appends a point; points with a non-finite coordinate are skipped (a gap, not a zero). */
    public Points add(double px, double py) {
        if (!Double.isFinite(px) || !Double.isFinite(py)) {
            return this;
        }
        if (size == x.length) {
            x = Arrays.copyOf(x, size * 2);
            y = Arrays.copyOf(y, size * 2);
        }
        x[size] = px;
        y[size] = py;
        size++;
        return this;
    }

    public int size() {
        return size;
    }

    public boolean isEmpty() {
        return size == 0;
    }

    public double x(int i) {
        check(i);
        return x[i];
    }

    public double y(int i) {
        check(i);
        return y[i];
    }

    private void check(int i) {
        if (i < 0 || i >= size) {
            throw new IndexOutOfBoundsException(i + " of " + size);
        }
    }
}
