package org.ardusim.mavlink;

/** MAV_DATA_STREAM groups of REQUEST_DATA_STREAM (deprecated in MAVLink, still what ArduPilot's SRn_ rates use). */
public final class MavDataStream {
    public static final int ALL = 0;
    public static final int RAW_SENSORS = 1;
    public static final int EXTENDED_STATUS = 2;
    public static final int RC_CHANNELS = 3;
    public static final int RAW_CONTROLLER = 4;
    public static final int POSITION = 6;
    public static final int EXTRA1 = 10;
    public static final int EXTRA2 = 11;
    public static final int EXTRA3 = 12;

    private MavDataStream() {
    }
}
