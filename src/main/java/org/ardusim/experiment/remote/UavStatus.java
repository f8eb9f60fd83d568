package org.ardusim.experiment.remote;

/**
 * What a real UAV tells the companion about itself, about twice a second and right after each command: the status
 * beacon's contents.
 *
 * @param uavId          the UAV's real id
 * @param state          its runner's state name ({@code RealUavRunner.RealUavState}, e.g. WAITING_SETUP)
 * @param latDeg         latitude (NaN before the first position)
 * @param lonDeg         longitude (NaN before the first position)
 * @param altRelM        altitude above home, metres (NaN before the first position)
 * @param headingDeg     heading, clockwise from north
 * @param speedMps       ground speed
 * @param mode           flight mode name (e.g. GUIDED), empty when unknown
 * @param armed          armed flag
 * @param batteryPercent remaining battery 0..100, negative when unknown
 * @param batteryVolts   battery voltage, NaN when unknown
 * @param protocol       the protocol's name
 * @param protocolState  the protocol's own state for this UAV, or empty
 * @param ackSession     session of the last command it accepted (0 for none)
 * @param ackSeq         sequence number of that command (0 for none)
 * @param ackText        one line: what it did with that command (e.g. "LAND sent", "refused: not waiting for setup")
 */
public record UavStatus(int uavId, String state, double latDeg, double lonDeg, double altRelM, double headingDeg,
        double speedMps, String mode, boolean armed, double batteryPercent, double batteryVolts, String protocol,
        String protocolState, long ackSession, long ackSeq, String ackText) {
}
