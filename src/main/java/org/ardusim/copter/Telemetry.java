package org.ardusim.copter;

import org.ardusim.mavlink.CopterMode;

/**
 * Everything known about one UAV at one instant, immutable, published whole through a volatile reference
 * (readers never lock and never see half an update). NaN means "not received yet".
 *
 * @param uavId              ArduSim's UAV number (0-based)
 * @param state              the Controller's state machine state
 * @param linkUp             heartbeats are flowing
 * @param latitudeDeg        WGS84 latitude
 * @param longitudeDeg       WGS84 longitude
 * @param altitudeAmslM      altitude above mean sea level
 * @param altitudeRelM       altitude above home
 * @param localEastM         metres east of the experiment origin (local x)
 * @param localNorthM        metres north of the experiment origin (local y)
 * @param utmEastingM        UTM easting (NaN until geodesy is available)
 * @param utmNorthingM       UTM northing
 * @param utmZone            UTM zone number (0 when unknown)
 * @param velocityNorthMps   ground velocity north
 * @param velocityEastMps    ground velocity east
 * @param velocityDownMps    ground velocity down
 * @param groundSpeedMps     horizontal speed
 * @param headingDeg         heading 0..360
 * @param mode               ArduCopter mode (null before the first heartbeat or when unknown)
 * @param customMode         raw HEARTBEAT custom_mode
 * @param armed              motors armed
 * @param flying             in the air (EXTENDED_SYS_STATE, else armed and above 0.3 m)
 * @param batteryVoltageV    battery voltage
 * @param batteryPercent     remaining charge, -1 unknown
 * @param batteryConsumedMah charge consumed, -1 unknown
 * @param currentWaypoint    current mission item (MISSION_CURRENT), -1 unknown
 * @param missionState       MISSION_CURRENT's mission_state (MAVLink MISSION_STATE: 1 no mission, 2 not started,
 *                           3 active, 4 paused, 5 complete), -1 unknown (not sent, or 0 from an old vehicle).
 *                           ArduCopter 4.7 resets its mission when it disarms: after an AUTO mission that ends
 *                           with LAND it reports seq 1, active, not complete
 * @param lastReachedWaypoint last MISSION_ITEM_REACHED seq, -1 none
 * @param homeLatitudeDeg    home latitude (HOME_POSITION)
 * @param homeLongitudeDeg   home longitude
 * @param homeAltitudeAmslM  home altitude AMSL
 * @param lastHeartbeatNanos loop clock of the last vehicle heartbeat, 0 never
 * @param positionNanos      loop clock of the last position, 0 never
 * @param readiness          what the vehicle says about being ready to arm ({@link Readiness})
 */
public record Telemetry(int uavId, ControllerState state, boolean linkUp, double latitudeDeg, double longitudeDeg,
                        double altitudeAmslM, double altitudeRelM, double localEastM, double localNorthM,
                        double utmEastingM, double utmNorthingM, int utmZone, double velocityNorthMps,
                        double velocityEastMps, double velocityDownMps, double groundSpeedMps, double headingDeg,
                        CopterMode mode, long customMode, boolean armed, boolean flying, double batteryVoltageV,
                        int batteryPercent, int batteryConsumedMah, int currentWaypoint, int missionState,
                        int lastReachedWaypoint,
                        double homeLatitudeDeg, double homeLongitudeDeg, double homeAltitudeAmslM,
                        long lastHeartbeatNanos, long positionNanos, Readiness readiness) {

    /** The snapshot before anything arrived. */
    public static Telemetry initial(int uavId) {
        double n = Double.NaN;
        return new Telemetry(uavId, ControllerState.CONNECTING, false, n, n, n, n, n, n, n, n, 0, n, n, n, n, n, null,
                -1, false, false, n, -1, -1, -1, -1, -1, n, n, n, 0, 0, Readiness.UNKNOWN);
    }

    /** MISSION_STATE_ACTIVE. */
    public static final int MISSION_ACTIVE = 3;
    /** MISSION_STATE_COMPLETE: ArduCopter ran its last item (and says so again after landing). */
    public static final int MISSION_COMPLETE = 5;

    /** True when the vehicle reports its mission complete (MISSION_CURRENT mission_state). */
    public boolean missionComplete() {
        return missionState == MISSION_COMPLETE;
    }

    /** True once a position arrived. */
    public boolean hasPosition() {
        return positionNanos != 0;
    }

    /**
     * Ready to arm and fly on its position, as the vehicle publishes it: pre-arm checks passing, EKF using an
     * absolute position, GPS fix, and a position received ({@link Readiness#ready}).
     */
    public boolean readyToArm() {
        return hasPosition() && readiness.ready();
    }

    /**
     * Why it is not {@link #readyToArm} in a few words, for a progress line or an error ("no position yet, GPS fix
     * 1", "EKF not using GPS (flags 0xa7): PreArm: Need Position Estimate"); "ready" when it is.
     */
    public String whyNotReadyToArm() {
        if (hasPosition()) {
            return readiness.why();
        }
        return "no position yet" + (readiness.ready() ? "" : ", " + readiness.why());
    }

    /** True once HOME_POSITION arrived. */
    public boolean hasHome() {
        return !Double.isNaN(homeLatitudeDeg);
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT,
                "UAV %d [%s] %s%s lat=%.7f lon=%.7f rel=%.2fm x=%.1f y=%.1f gs=%.1fm/s hdg=%.0f wp=%d bat=%.2fV",
                uavId, state, mode, armed ? " ARMED" : "", latitudeDeg, longitudeDeg, altitudeRelM, localEastM,
                localNorthM, groundSpeedMps, headingDeg, currentWaypoint, batteryVoltageV);
    }
}
