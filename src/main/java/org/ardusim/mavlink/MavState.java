package org.ardusim.mavlink;

/** MAV_STATE values of HEARTBEAT.system_status. */
public final class MavState {
    public static final int UNINIT = 0;
    public static final int BOOT = 1;
    public static final int CALIBRATING = 2;
    public static final int STANDBY = 3;
    public static final int ACTIVE = 4;
    public static final int CRITICAL = 5;
    public static final int EMERGENCY = 6;
    public static final int POWEROFF = 7;
    public static final int FLIGHT_TERMINATION = 8;

    private MavState() {
    }
}
