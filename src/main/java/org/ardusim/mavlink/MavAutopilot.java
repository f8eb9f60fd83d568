package org.ardusim.mavlink;

/** MAV_AUTOPILOT values of HEARTBEAT.autopilot. */
public final class MavAutopilot {
    public static final int GENERIC = 0;
    public static final int ARDUPILOTMEGA = 3;
    public static final int INVALID = 8;
    public static final int PX4 = 12;

    private MavAutopilot() {
    }
}
