package org.ardusim.mavlink;

/** MAV_CMD numbers used by ArduSim (common.xml), prefix {@code MAV_CMD_} dropped. */
public final class MavCmd {
    public static final int NAV_WAYPOINT = 16;
    public static final int NAV_LOITER_UNLIM = 17;
    public static final int NAV_LOITER_TURNS = 18;
    public static final int NAV_LOITER_TIME = 19;
    public static final int NAV_RETURN_TO_LAUNCH = 20;
    public static final int NAV_LAND = 21;
    public static final int NAV_TAKEOFF = 22;
    public static final int NAV_SPLINE_WAYPOINT = 82;
    public static final int NAV_GUIDED_ENABLE = 92;
    public static final int NAV_DELAY = 93;
    public static final int CONDITION_DELAY = 112;
    public static final int CONDITION_YAW = 115;
    public static final int DO_SET_MODE = 176;
    public static final int DO_JUMP = 177;
    public static final int DO_CHANGE_SPEED = 178;
    public static final int DO_SET_HOME = 179;
    public static final int DO_REPOSITION = 192;
    public static final int DO_PAUSE_CONTINUE = 193;
    public static final int DO_SET_MISSION_CURRENT = 224;
    public static final int PREFLIGHT_REBOOT_SHUTDOWN = 246;
    public static final int MISSION_START = 300;
    public static final int COMPONENT_ARM_DISARM = 400;
    public static final int RUN_PREARM_CHECKS = 401;
    public static final int GET_HOME_POSITION = 410;
    public static final int SET_MESSAGE_INTERVAL = 511;
    public static final int GET_MESSAGE_INTERVAL = 510;
    public static final int REQUEST_MESSAGE = 512;
    public static final int REQUEST_AUTOPILOT_CAPABILITIES = 520;

    /** Value of param2 of COMPONENT_ARM_DISARM that forces arming or disarming. */
    public static final float ARM_DISARM_FORCE = 21196f;

    private MavCmd() {
    }
}
