package org.ardusim.mavlink;

/** MAV_RESULT: the result field of COMMAND_ACK. */
public final class MavResult {
    public static final int ACCEPTED = 0;
    public static final int TEMPORARILY_REJECTED = 1;
    public static final int DENIED = 2;
    public static final int UNSUPPORTED = 3;
    public static final int FAILED = 4;
    public static final int IN_PROGRESS = 5;
    public static final int CANCELLED = 6;

    private static final String[] NAMES = {"ACCEPTED", "TEMPORARILY_REJECTED", "DENIED", "UNSUPPORTED", "FAILED",
        "IN_PROGRESS", "CANCELLED"};

    private MavResult() {
    }

    public static String name(int result) {
        return result >= 0 && result < NAMES.length ? NAMES[result] : "RESULT_" + result;
    }
}
