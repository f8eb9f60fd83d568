package org.ardusim.gui.map;

import java.util.Arrays;

/**
 * An immutable view of a flown path: the first {@link #size()} points of arrays that only ever grow past that
 * size (see {@link PathRecorder}), so a snapshot of 500 long paths costs no copying. Points are local metres
 * east/north of the experiment origin.
 */
public final class PathTrack {
    private static final PathTrack EMPTY = new PathTrack(new double[0], new double[0], 0, new double[] {
        Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY});

    private final double[] eastM;
    private final double[] northM;
    private final int size;
    private final double minEastM;
    private final double minNorthM;
    private final double maxEastM;
    private final double maxNorthM;

    /** A view of the first {@code size} points, whose bounding box is {minE, minN, maxE, maxN}. */
    PathTrack(double[] eastM, double[] northM, int size, double[] box) {
        this.eastM = eastM;
        this.northM = northM;
        this.size = size;
        this.minEastM = box[0];
        this.minNorthM = box[1];
        this.maxEastM = box[2];
        this.maxNorthM = box[3];
    }

    /** The empty path. */
    public static PathTrack empty() {
        return EMPTY;
    }

    /** A path of the given points (copied). */
    public static PathTrack of(double[] eastM, double[] northM) {
        if (eastM.length != northM.length) {
            throw new IllegalArgumentException("east and north differ in length");
        }
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (int i = 0; i < eastM.length; i++) {
            box[0] = Math.min(box[0], eastM[i]);
            box[1] = Math.min(box[1], northM[i]);
            box[2] = Math.max(box[2], eastM[i]);
            box[3] = Math.max(box[3], northM[i]);
        }
        return new PathTrack(eastM.clone(), northM.clone(), eastM.length, box);
    }

    /** West edge of the bounding box (+∞ when empty). */
    public double minEastM() {
        return minEastM;
    }

    public double minNorthM() {
        return minNorthM;
    }

    public double maxEastM() {
        return maxEastM;
    }

    public double maxNorthM() {
        return maxNorthM;
    }

    public int size() {
        return size;
    }

    public double eastM(int i) {
        checkIndex(i);
        return eastM[i];
    }

    public double northM(int i) {
        checkIndex(i);
        return northM[i];
    }

    /** Direct access for painting loops: index only below {@link #size()}. */
    double[] eastArray() {
        return eastM;
    }

    double[] northArray() {
        return northM;
    }

    private void checkIndex(int i) {
        if (i < 0 || i >= size) {
            throw new IndexOutOfBoundsException(i + " of " + size);
        }
    }

    @Override
    public String toString() {
        return "PathTrack[" + size + " points" + (size > 0 ? ", last " + eastM[size - 1] + " E "
                + northM[size - 1] + " N" : "") + "]";
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PathTrack p && p.size == size
                && Arrays.equals(eastM, 0, size, p.eastM, 0, size)
                && Arrays.equals(northM, 0, size, p.northM, 0, size);
    }

    @Override
    public int hashCode() {
        int h = size;
        for (int i = 0; i < size; i++) {
            h = 31 * h + Double.hashCode(eastM[i]) * 17 + Double.hashCode(northM[i]);
        }
        return h;
    }
}
