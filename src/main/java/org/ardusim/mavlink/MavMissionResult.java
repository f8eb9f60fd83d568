package org.ardusim.mavlink;

/** MAV_MISSION_RESULT: the type field of MISSION_ACK. */
public final class MavMissionResult {
    public static final int ACCEPTED = 0;
    public static final int ERROR = 1;
    public static final int UNSUPPORTED_FRAME = 2;
    public static final int UNSUPPORTED = 3;
    public static final int NO_SPACE = 4;
    public static final int INVALID = 5;
    public static final int INVALID_PARAM1 = 6;
    public static final int INVALID_PARAM2 = 7;
    public static final int INVALID_PARAM3 = 8;
    public static final int INVALID_PARAM4 = 9;
    public static final int INVALID_PARAM5_X = 10;
    public static final int INVALID_PARAM6_Y = 11;
    public static final int INVALID_PARAM7 = 12;
    public static final int INVALID_SEQUENCE = 13;
    public static final int DENIED = 14;
    public static final int OPERATION_CANCELLED = 15;

    private static final String[] NAMES = {"ACCEPTED", "ERROR", "UNSUPPORTED_FRAME", "UNSUPPORTED", "NO_SPACE",
        "INVALID", "INVALID_PARAM1", "INVALID_PARAM2", "INVALID_PARAM3", "INVALID_PARAM4", "INVALID_PARAM5_X",
        "INVALID_PARAM6_Y", "INVALID_PARAM7", "INVALID_SEQUENCE", "DENIED", "OPERATION_CANCELLED"};

    private MavMissionResult() {
    }

    public static String name(int result) {
        return result >= 0 && result < NAMES.length ? NAMES[result] : "MISSION_RESULT_" + result;
    }
}
