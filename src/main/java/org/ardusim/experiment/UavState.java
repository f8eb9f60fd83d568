package org.ardusim.experiment;

/**
 * The latest state of one UAV, as the GUI's map and table show it: a neutral copy of the controller's telemetry
 * (no copter types), taken by {@link ExperimentRunner#uavStates()}.
 *
 * @param id             UAV id, from 0
 * @param latDeg         latitude, degrees ({@code NaN} before the first position)
 * @param lonDeg         longitude, degrees
 * @param eastM          metres east of the experiment origin
 * @param northM         metres north of the experiment origin
 * @param altM           metres above the experiment origin
 * @param speedMps       ground speed, m/s
 * @param headingDeg     heading, degrees clockwise from north
 * @param mode           flight mode name, {@code ""} when unknown
 * @param batteryPercent remaining battery, percent ({@code NaN} when unknown)
 * @param flying         whether the vehicle says it is in the air
 * @param protocolState  the protocol's word for this UAV ({@link org.ardusim.protocol.Protocol#uavState}),
 *                       {@code ""} when it has none
 */
public record UavState(int id, double latDeg, double lonDeg, double eastM, double northM, double altM,
        double speedMps, double headingDeg, String mode, double batteryPercent, boolean flying,
        String protocolState) {

    /** Whether a position arrived yet. */
    public boolean hasPosition() {
        return Double.isFinite(latDeg) && Double.isFinite(eastM);
    }
}
