package org.ardusim.experiment.collision;

import java.util.Locale;

/**
 * Two UAVs too close, found at one check.
 *
 * @param timeS                when (the latest time of the two positions), seconds
 * @param uavA                 the lower UAV id
 * @param uavB                 the higher UAV id
 * @param xM                   midpoint between them, metres east of the origin
 * @param yM                   midpoint, metres north
 * @param zM                   midpoint, metres up
 * @param horizontalDistanceM  horizontal distance between them, metres
 * @param altitudeDifferenceM  absolute altitude difference, metres
 */
public record CollisionEvent(double timeS, int uavA, int uavB, double xM, double yM, double zM,
        double horizontalDistanceM, double altitudeDifferenceM) {
    public CollisionEvent {
        if (uavA >= uavB) {
            throw new IllegalArgumentException("uavA must be lower than uavB, got " + uavA + " and " + uavB);
        }
    }

    /** One log line: {@code collision between UAV 3 and UAV 7 at t=12.5 s, (10.0, -4.2, 20.0) m: 3.1 m apart ...}. */
    public String describe() {
        return String.format(Locale.ROOT,
                "collision between UAV %d and UAV %d at t=%.1f s, at (%.1f, %.1f, %.1f) m: %.2f m apart horizontally,"
                        + " %.2f m in altitude",
                uavA, uavB, timeS, xM, yM, zM, horizontalDistanceM, altitudeDifferenceM);
    }
}
