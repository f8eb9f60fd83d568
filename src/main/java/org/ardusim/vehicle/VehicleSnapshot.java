package org.ardusim.vehicle;

import org.ardusim.mavlink.CopterMode;

/**
 * An immutable view of one vehicle, published by the physics thread every 10 steps: mode and sub-state, armed and
 * landed, position (lat/lon, altitude above home, local metres x north / y east / z up from the boot point),
 * velocity, heading, battery, current mission item, vehicle time and the number of GCS links.
 */
public record VehicleSnapshot(int index, int sysId, CopterMode mode, String state, boolean armed, boolean landed,
                              double latDeg, double lonDeg, double altRelM, double xM, double yM, double zM,
                              double vxMps, double vyMps, double vzMps, double headingDeg, int batteryPercent,
                              double batteryV, int missionSeq, double timeS, int links) {
}
