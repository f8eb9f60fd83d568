package org.ardusim.gui.map;

import java.util.Arrays;

/**
 * Records one UAV's flown path for the map, from one writer thread; {@link #track()} hands out an immutable
 * {@link PathTrack} view without copying (points are written only past the sizes of views already handed out;
 * the arrays are replaced, never shrunk, when they fill up). Publish the tracks through a {@link MapSnapshot}
 * (e.g. {@link LatestSnapshot#publish}) so the event thread sees them safely.
 *
 * <p>Points closer than {@code minStepM} to the last one are skipped, which bounds the memory of a hovering UAV.
 */
public final class PathRecorder {
    private final double minStepM;
    private double[] east = new double[64];
    private double[] north = new double[64];
    private int size;
    private final double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
        Double.NEGATIVE_INFINITY};

    /** @param minStepM points closer than this to the previous one are not recorded (0 keeps all) */
    public PathRecorder(double minStepM) {
        if (!(minStepM >= 0)) {
            throw new IllegalArgumentException("minStepM must be >= 0, got " + minStepM);
        }
        this.minStepM = minStepM;
    }

    /** Adds a point (local metres); returns whether it was kept. Single writer thread only. */
    public boolean add(double eastM, double northM) {
        if (size > 0) {
            double de = eastM - east[size - 1];
            double dn = northM - north[size - 1];
            if (de * de + dn * dn < minStepM * minStepM) {
                return false;
            }
        }
        if (size == east.length) {
            east = Arrays.copyOf(east, size * 2);
            north = Arrays.copyOf(north, size * 2);
        }
        east[size] = eastM;
        north[size] = northM;
        size++;
        box[0] = Math.min(box[0], eastM);
        box[1] = Math.min(box[1], northM);
        box[2] = Math.max(box[2], eastM);
        box[3] = Math.max(box[3], northM);
        return true;
    }

    public int size() {
        return size;
    }

    /** The points so far, as an immutable view. */
    public PathTrack track() {
        return new PathTrack(east, north, size, box);
    }
}
