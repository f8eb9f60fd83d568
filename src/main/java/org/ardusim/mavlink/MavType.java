package org.ardusim.mavlink;

/** MAV_TYPE values ArduSim sends or recognises in HEARTBEAT.type. */
public final class MavType {
    public static final int GENERIC = 0;
    public static final int FIXED_WING = 1;
    public static final int QUADROTOR = 2;
    public static final int GCS = 6;
    public static final int HEXAROTOR = 13;
    public static final int OCTOROTOR = 14;
    public static final int ONBOARD_CONTROLLER = 18;

    private MavType() {
    }
}
