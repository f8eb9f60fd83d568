package org.ardusim.radio;

/**
 * Where each UAV is, in local metres (x east, y north, z up) of one common origin. Implemented by
 * whoever flies the UAVs; called by the medium under its lock, so it must be fast, must not block
 * and must not call back into the radio.
 */
@FunctionalInterface
public interface PositionSource {

    /** Writes the current position of UAV {@code uavId} into {@code outM[0..2]}, in metres. */
    void positionM(int uavId, double[] outM);

    /** A source where UAV i stays at {@code xyzM[i]}; handy for tests and benchmarks. */
    static PositionSource fixed(double[][] xyzM) {
        double[][] copy = new double[xyzM.length][];
        for (int i = 0; i < xyzM.length; i++) {
            copy[i] = xyzM[i].clone();
        }
        return (uavId, outM) -> System.arraycopy(copy[uavId], 0, outM, 0, 3);
    }
}
