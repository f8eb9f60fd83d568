package org.ardusim.gui.map;

import java.util.Objects;

/**
 * What the GUI shows of one UAV at one instant: immutable, published whole by whoever adapts the live
 * telemetry (the runner wiring) and read on the event thread.
 *
 * @param id             UAV id (0-based, as in the experiment)
 * @param latDeg         latitude (WGS84)
 * @param lonDeg         longitude (WGS84)
 * @param eastM          metres east of the experiment origin (the map draws in these)
 * @param northM         metres north of the experiment origin
 * @param altM           altitude above home, metres
 * @param speedMps       ground speed
 * @param headingDeg     heading, clockwise from north
 * @param mode           flight mode name (e.g. {@code AUTO}), or empty
 * @param batteryPercent remaining battery 0..100, or negative when unknown
 * @param protocolState  the protocol's own state for this UAV (e.g. mbcap's {@code STAND_STILL}), or empty
 * @param collided       whether the collision detector marked this UAV
 */
public record UavSnapshot(int id, double latDeg, double lonDeg, double eastM, double northM, double altM,
        double speedMps, double headingDeg, String mode, double batteryPercent, String protocolState,
        boolean collided) {

    public UavSnapshot {
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(protocolState, "protocolState");
    }
}
