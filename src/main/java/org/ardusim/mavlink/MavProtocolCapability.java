package org.ardusim.mavlink;

/** MAV_PROTOCOL_CAPABILITY bits of AUTOPILOT_VERSION.capabilities. */
public final class MavProtocolCapability {
    public static final long MISSION_FLOAT = 1;
    public static final long PARAM_FLOAT = 2;
    public static final long MISSION_INT = 4;
    public static final long COMMAND_INT = 8;
    public static final long PARAM_ENCODE_BYTEWISE = 16;
    public static final long FTP = 32;
    public static final long SET_ATTITUDE_TARGET = 64;
    public static final long SET_POSITION_TARGET_LOCAL_NED = 128;
    public static final long SET_POSITION_TARGET_GLOBAL_INT = 256;
    public static final long TERRAIN = 512;
    public static final long FLIGHT_TERMINATION = 2048;
    public static final long COMPASS_CALIBRATION = 4096;
    public static final long MAVLINK2 = 8192;
    public static final long MISSION_FENCE = 16384;
    public static final long MISSION_RALLY = 32768;
    public static final long PARAM_ENCODE_C_CAST = 131072;

    private MavProtocolCapability() {
    }
}
