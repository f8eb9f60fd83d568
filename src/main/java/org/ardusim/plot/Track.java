package org.ardusim.plot;

import java.util.Objects;

/**
 * One UAV's path in the local plane for the map picture: metres east and north of the experiment origin.
 *
 * @param uavId  whose path (its colour)
 * @param eastM  east coordinates
 * @param northM north coordinates, as many
 */
public record Track(int uavId, double[] eastM, double[] northM) {
    public Track {
        Objects.requireNonNull(eastM, "eastM");
        Objects.requireNonNull(northM, "northM");
        if (eastM.length != northM.length) {
            throw new IllegalArgumentException("east and north differ in length");
        }
    }

    public int size() {
        return eastM.length;
    }
}
