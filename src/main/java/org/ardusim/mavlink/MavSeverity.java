package org.ardusim.mavlink;

/** MAV_SEVERITY values of STATUSTEXT.severity. */
public final class MavSeverity {
    public static final int EMERGENCY = 0;
    public static final int ALERT = 1;
    public static final int CRITICAL = 2;
    public static final int ERROR = 3;
    public static final int WARNING = 4;
    public static final int NOTICE = 5;
    public static final int INFO = 6;
    public static final int DEBUG = 7;

    private MavSeverity() {
    }
}
